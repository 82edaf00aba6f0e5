#include "cli/command.hpp"

#include "core/error.hpp"

namespace shapeflow::cli {

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("case", options.case_file, "case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  command.add_option("-o,--output", options.output_dir, "output folder");
  command
      .add_option("--set", options.overrides,
                  "override a key of the case: --set section.key=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  command.add_flag("--print-config", options.print_config,
                   "print the full resolved case (defaults filled in) and exit");
}

std::filesystem::path prepare_output_dir(const CommonOptions& options) {
  if (options.output_dir.empty()) throw InputError("no output folder: pass -o DIR");
  const std::filesystem::path dir = options.output_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output folder " + dir.string() + ": " + ec.message());
  std::filesystem::remove(dir / "summary.json", ec);
  return dir;
}

}  // namespace shapeflow::cli

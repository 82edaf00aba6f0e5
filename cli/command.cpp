#include "cli/command.hpp"

#include <sstream>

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

void start_flow_from(flow::NavierStokes& flow, const std::string& checkpoint) {
  if (!std::filesystem::exists(checkpoint))
    throw InputError("--initial-flow " + checkpoint + ": no such file");
  try {
    flow.start_from(checkpoint);
  } catch (const InputError& e) {
    throw InputError("--initial-flow: " + std::string(e.what()));
  }
}

std::string case_without_run_and_output(const std::string& resolved) {
  std::string kept, line;
  std::istringstream in(resolved);
  bool keep = true;
  while (std::getline(in, line)) {
    if (line.rfind("[", 0) == 0)
      keep = line.rfind("[run]", 0) != 0 && line.rfind("[output]", 0) != 0;
    if (keep) kept += line + "\n";
  }
  return kept;
}

}  // namespace shapeflow::cli

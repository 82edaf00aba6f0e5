#include "core/io/summary_json.hpp"

#include "core/io/atomic_file.hpp"
#include "core/version.hpp"

namespace shapeflow {

Json provenance(const std::string& command, const std::string& case_file) {
  Json p;
  p["code_version"] = code_version();
  p["date"] = utc_timestamp();
  p["command"] = command;
  p["case_file"] = case_file;
  return p;
}

void write_summary(const std::filesystem::path& output_dir, const Json& summary) {
  write_text_atomically(output_dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace shapeflow

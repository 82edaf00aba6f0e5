#pragma once
// summary.json: the last file a run writes, atomically, so a folder with a summary is a finished
// run (design contract). Every summary carries the same provenance block.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace shapeflow {

using Json = nlohmann::ordered_json;

// {"code_version", "date", "command", "case_file"} for the top of a summary.
Json provenance(const std::string& command, const std::string& case_file);

void write_summary(const std::filesystem::path& output_dir, const Json& summary);

}  // namespace shapeflow

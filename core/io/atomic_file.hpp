#pragma once
// Outputs are written under a temporary name and renamed when complete, so that an interrupted run
// never leaves a file that looks finished.
#include <filesystem>
#include <string>

namespace shapeflow {

// The temporary name a file is written under before its rename: "dir/.name.partial".
std::filesystem::path partial_path(const std::filesystem::path& final_path);

// Renames the partial file onto its final name (atomic on one file system).
void commit_partial(const std::filesystem::path& final_path);

void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace shapeflow

#include "core/io/atomic_file.hpp"

#include <fstream>

#include "core/error.hpp"

namespace shapeflow {

std::filesystem::path partial_path(const std::filesystem::path& final_path) {
  std::string name = final_path.filename().string();
  name.insert(0, 1, '.');
  name.append(".partial");
  return final_path.parent_path() / name;
}

void commit_partial(const std::filesystem::path& final_path) {
  std::error_code ec;
  std::filesystem::rename(partial_path(final_path), final_path, ec);
  if (ec)
    throw Error("could not rename " + partial_path(final_path).string() + " to " +
                final_path.string() + ": " + ec.message());
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  {
    std::ofstream out(partial_path(path), std::ios::binary | std::ios::trunc);
    if (!out) throw Error("could not open " + partial_path(path).string() + " for writing");
    out << text;
    out.flush();
    if (!out) throw Error("could not write " + partial_path(path).string());
  }
  commit_partial(path);
}

}  // namespace shapeflow

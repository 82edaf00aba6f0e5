#include <gtest/gtest.h>

#include <fstream>

#include "core/io/atomic_file.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

TEST(AtomicFile, WritesUnderAPartialNameThenRenames) {
  const auto dir = test::fresh_temp_dir("atomic");
  EXPECT_EQ(partial_path(dir / "summary.json"), dir / ".summary.json.partial");
  write_text_atomically(dir / "summary.json", "{}\n");
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / ".summary.json.partial"));
  std::ifstream in(dir / "summary.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "{}\n");
}

}  // namespace
}  // namespace shapeflow

// `shapeflow shape`, run as a user runs it: good cases write their files, bad input gives one
// clear message naming the file, line and key, exit code 2, and leaves no output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

using test::run;

class ShapeCommand : public testing::Test {
 protected:
  std::filesystem::path dir = test::fresh_temp_dir("cli-shape");
  std::filesystem::path out = dir / "out";
  std::string write_case(const std::string& text) {
    std::ofstream(dir / "case.toml") << text;
    return (dir / "case.toml").string();
  }
  // Runs a bad case; checks the exit code, the message and that nothing was written.
  void expect_rejected(const std::string& text, const std::string& message) {
    const test::Result r = run("shape " + write_case(text) + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one message: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "output written for a bad case";
  }
  std::string file() const { return (dir / "case.toml").string(); }
};

const std::string good = "[shape]\nkind = \"spheroid\"\naspect_ratio = 2.5\nd_eq = 1e-3\n";

TEST_F(ShapeCommand, WritesSummaryMarkersAndSpheres) {
  const test::Result r = run("shape " + write_case(good) + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name :
       {"summary.json", "markers.h5", "markers.xmf", "spheres.h5", "spheres.xmf"})
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_NEAR(summary["mass_properties"]["d_eq"].get<double>(), 1e-3, 1e-15);
  EXPECT_LT(summary["markers"]["area_sum_relative_error"].get<double>(), 1e-10);
  EXPECT_EQ(summary["filling"]["spheres"].get<int>(), 8);
  EXPECT_LT(std::abs(summary["filling"]["volume_error"].get<double>()), 0.05);
  for (const auto& entry : std::filesystem::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos);
}

TEST_F(ShapeCommand, SetOverridesAndPrintConfig) {
  const test::Result r =
      run("shape " + write_case(good) + " --set filling.spheres=3 --print-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("spheres = 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("d_eq_over_h = 16.0"), std::string::npos) << r.output;
}

TEST_F(ShapeCommand, RejectsAnUnknownKey) {
  expect_rejected(good + "colour = \"red\"\n", file() + ":5: shape.colour: unknown key");
}

TEST_F(ShapeCommand, RejectsAMisspeltKey) {
  expect_rejected("[shape]\nkind = \"spheroid\"\naspect_raito = 2.5\nd_eq = 1e-3\n",
                  file() + ":3: shape.aspect_raito: unknown key; did you mean shape.aspect_ratio?");
}

TEST_F(ShapeCommand, RejectsANegativeAspectRatio) {
  expect_rejected("[shape]\nkind = \"spheroid\"\naspect_ratio = -2.5\nd_eq = 1e-3\n",
                  file() + ":3: shape.aspect_ratio: expected a number > 0, got -2.5");
}

TEST_F(ShapeCommand, RejectsAnUnknownShapeKind) {
  const test::Result r = run("shape " + write_case("[shape]\nkind = \"ellipsoid\"\nd_eq = 1e-3\n") +
                             " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file() + ":2: shape.kind: unknown shape \"ellipsoid\""),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("spheroid: an ellipsoid of revolution"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ShapeCommand, RejectsAMissingStlFile) {
  expect_rejected("[shape]\nkind = \"mesh\"\nfile = \"missing.stl\"\n",
                  file() + ":3: shape.file: no such mesh file");
}

TEST_F(ShapeCommand, RejectsAnOpenStlFile) {
  auto open = test::unit_cube_mesh();
  open.triangles.pop_back();
  test::write_mesh(dir / "open.stl", open);
  expect_rejected("[shape]\nkind = \"mesh\"\nfile = \"open.stl\"\n",
                  file() + ":3: shape.file: the surface in");
}

TEST_F(ShapeCommand, RejectsANonNumericValue) {
  expect_rejected("[shape]\nkind = \"spheroid\"\naspect_ratio = \"two\"\nd_eq = 1e-3\n",
                  file() + ":3: shape.aspect_ratio: expected a number, got the string \"two\"");
}

TEST_F(ShapeCommand, RunsAStlMesh) {
  test::write_mesh(dir / "body.stl", test::spheroid_mesh(1.0, 2.0, 4));
  const test::Result r = run("shape " +
                             write_case("[shape]\nkind = \"mesh\"\nfile = \"body.stl\"\n"
                                        "scale = 1e-3\n[filling]\nspheres = 4\n") +
                             " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
}

}  // namespace
}  // namespace shapeflow

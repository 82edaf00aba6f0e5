// Shapes chosen by name from a case file.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/shapes/shape_factory.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

Case load(const std::filesystem::path& dir, const std::string& text) {
  std::ofstream(dir / "case.toml") << text;
  const CaseFile file = CaseFile::load(dir / "case.toml");
  Schema schema;
  declare_shape_keys(schema, file);
  return file.validate(schema);
}

TEST(ShapeFactory, BuildsEachKindByName) {
  const auto dir = test::fresh_temp_dir("factory");
  test::write_mesh(dir / "cube.off", test::unit_cube_mesh());
  for (const std::string text :
       {"[shape]\nkind = \"sphere\"\nd_eq = 1e-3\n",
        "[shape]\nkind = \"spheroid\"\nd_eq = 1e-3\naspect_ratio = 2.5\n",
        "[shape]\nkind = \"cylinder\"\nd_eq = 1e-3\naspect_ratio = 0.2\n",
        "[shape]\nkind = \"spherocylinder\"\nd_eq = 1e-3\naspect_ratio = 3\n",
        "[shape]\nkind = \"mesh\"\nfile = \"cube.off\"\nd_eq = 1e-3\n"}) {
    const Case c = load(dir, text);
    const ShapePtr shape = make_shape(c);
    EXPECT_EQ(shape->kind(), c.string("shape.kind"));
    EXPECT_NEAR(shape->mass_properties().d_eq(), 1e-3, 1e-15) << text;
  }
}

TEST(ShapeFactory, UnknownKindListsTheKnownOnes) {
  const auto dir = test::fresh_temp_dir("factory-unknown");
  try {
    load(dir, "[shape]\nkind = \"spheriod\"\nd_eq = 1e-3\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("case.toml:2: shape.kind: unknown shape \"spheriod\""), std::string::npos)
        << m;
    EXPECT_NE(m.find("did you mean spheroid?"), std::string::npos) << m;
    for (const auto& name : shape_kind_names()) EXPECT_NE(m.find(name), std::string::npos);
  }
}

TEST(ShapeFactory, KeysOfAnotherKindAreUnknown) {
  const auto dir = test::fresh_temp_dir("factory-keys");
  EXPECT_THROW(load(dir, "[shape]\nkind = \"sphere\"\nd_eq = 1e-3\naspect_ratio = 2\n"),
               InputError);
}

}  // namespace
}  // namespace shapeflow

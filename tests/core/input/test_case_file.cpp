// Case files: every bad input gives one clear message naming the file, the line and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/input/case_file.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

Schema demo_schema() {
  Schema s;
  s.string("shape.kind").one_of({"sphere", "spheroid"}).describe("particle shape");
  s.real("shape.aspect_ratio").positive().by_default(1.0).describe("c/a");
  s.real("shape.d_eq").with_unit("m").positive().describe("diameter");
  s.integer("filling.spheres").at_least(1).by_default(std::int64_t{8}).describe("count");
  s.boolean("output.fields").by_default(true).describe("write fields");
  s.real_list("output.times")
      .with_unit("s")
      .at_least(0.0)
      .by_default(std::vector<double>{})
      .describe("output times");
  s.string_list("output.fields_written")
      .one_of({"velocity", "pressure"})
      .by_default(std::vector<std::string>{"velocity"})
      .describe("fields");
  return s;
}

class CaseFileTest : public testing::Test {
 protected:
  std::filesystem::path dir = test::fresh_temp_dir("case");
  std::filesystem::path write(const std::string& text) {
    const auto path = dir / "case.toml";
    std::ofstream(path) << text;
    return path;
  }
  // The message of the InputError that validating `text` raises.
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      CaseFile::load(write(text), overrides).validate(demo_schema());
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string file() const { return (dir / "case.toml").string(); }
};

TEST_F(CaseFileTest, ReadsValuesAndFillsDefaults) {
  const Case c =
      CaseFile::load(write("[shape]\nkind = \"spheroid\"\nd_eq = 2\n")).validate(demo_schema());
  EXPECT_EQ(c.string("shape.kind"), "spheroid");
  EXPECT_EQ(c.real("shape.d_eq"), 2.0);  // an integer is a valid number
  EXPECT_EQ(c.real("shape.aspect_ratio"), 1.0);
  EXPECT_EQ(c.integer("filling.spheres"), 8);
  EXPECT_TRUE(c.boolean("output.fields"));
  EXPECT_EQ(c.where("shape.d_eq"), file() + ":3");
}

TEST_F(CaseFileTest, StringListsAreReadAndEachItemChecked) {
  const Case c = CaseFile::load(write("[shape]\nkind = \"sphere\"\nd_eq = 1\n[output]\n"
                                      "fields_written = [\"pressure\", \"velocity\"]\n"))
                     .validate(demo_schema());
  EXPECT_EQ(c.string_list("output.fields_written"),
            (std::vector<std::string>{"pressure", "velocity"}));
  EXPECT_EQ(CaseFile::load(write("[shape]\nkind = \"sphere\"\nd_eq = 1\n"))
                .validate(demo_schema())
                .string_list("output.fields_written"),
            std::vector<std::string>{"velocity"});
  const auto m = error_of(
      "[shape]\nkind = \"sphere\"\nd_eq = 1\n[output]\nfields_written = [\"vorticity\"]\n");
  EXPECT_NE(m.find(file() + ":5: output.fields_written"), std::string::npos) << m;
  EXPECT_NE(m.find("each one of velocity, pressure"), std::string::npos) << m;
  const auto wrong =
      error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n[output]\nfields_written = [1]\n");
  EXPECT_NE(wrong.find("a list of strings"), std::string::npos) << wrong;
}

TEST_F(CaseFileTest, UnknownKey) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\ncolour = \"red\"\n");
  EXPECT_NE(m.find(file() + ":4: shape.colour: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("the keys here are shape.kind, shape.aspect_ratio, shape.d_eq"),
            std::string::npos)
      << m;
}

TEST_F(CaseFileTest, MisspeltKeySuggestsTheRightOne) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\naspect_raito = 2\n");
  EXPECT_NE(
      m.find(file() + ":4: shape.aspect_raito: unknown key; did you mean shape.aspect_ratio?"),
      std::string::npos)
      << m;
}

TEST_F(CaseFileTest, MisspeltSection) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n[filing]\nspheres = 3\n");
  EXPECT_NE(m.find(file() + ":4: filing: unknown section; did you mean filling?"),
            std::string::npos)
      << m;
}

TEST_F(CaseFileTest, NegativeValue) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\naspect_ratio = -2.5\n");
  EXPECT_NE(m.find(file() + ":4: shape.aspect_ratio: expected a number > 0, got -2.5"),
            std::string::npos)
      << m;
}

TEST_F(CaseFileTest, NonNumericValue) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = \"one\"\n");
  EXPECT_NE(m.find(file() + ":3: shape.d_eq: expected a number, got the string \"one\""),
            std::string::npos)
      << m;
}

TEST_F(CaseFileTest, WrongTypes) {
  EXPECT_NE(error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n[filling]\nspheres = 8.5\n")
                .find(":5: filling.spheres: expected an integer, got 8.5"),
            std::string::npos);
  EXPECT_NE(error_of("[shape]\nkind = 3\nd_eq = 1\n").find("shape.kind: expected a string"),
            std::string::npos);
  EXPECT_NE(error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n[output]\ntimes = [1, -2]\n")
                .find("output.times: expected a list of numbers each >= 0"),
            std::string::npos);
}

TEST_F(CaseFileTest, ValueNotAmongTheChoices) {
  const auto m = error_of("[shape]\nkind = \"cube\"\nd_eq = 1\n");
  EXPECT_NE(m.find(":2: shape.kind: expected one of sphere, spheroid"), std::string::npos) << m;
}

TEST_F(CaseFileTest, MissingRequiredKeyPointsAtItsSection) {
  const auto m = error_of("# comment\n[shape]\nkind = \"sphere\"\n");
  EXPECT_NE(m.find(file() + ":2: shape.d_eq: missing required key (a number > 0 [m]: diameter)"),
            std::string::npos)
      << m;
}

TEST_F(CaseFileTest, AllProblemsAreReportedTogether) {
  const auto m = error_of("[shape]\nkind = \"sphere\"\nd_eq = -1\nshap = 2\n");
  EXPECT_NE(m.find("2 problems in the case"), std::string::npos) << m;
}

TEST_F(CaseFileTest, SyntaxErrorNamesLineAndColumn) {
  const auto m = error_of("[shape]\nkind = \"sphere\nd_eq = 1\n");
  EXPECT_NE(m.find(file() + ":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST_F(CaseFileTest, OverridesReplaceAndAddKeys) {
  const Case c = CaseFile::load(write("[shape]\nkind = \"sphere\"\nd_eq = 1\n"),
                                {"shape.d_eq=3e-3", "shape.kind=spheroid", "filling.spheres=16",
                                 "output.times=[0.5, 1.0]"})
                     .validate(demo_schema());
  EXPECT_EQ(c.real("shape.d_eq"), 3e-3);
  EXPECT_EQ(c.string("shape.kind"), "spheroid");  // a bare word is a string
  EXPECT_EQ(c.integer("filling.spheres"), 16);
  EXPECT_EQ(c.real_list("output.times"), (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(c.where("shape.d_eq"), "--set shape.d_eq");
}

TEST_F(CaseFileTest, BadOverridesNameTheOption) {
  EXPECT_NE(error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n", {"shape.d_eq=abc"})
                .find("--set shape.d_eq: expected a number, got the string \"abc\""),
            std::string::npos);
  EXPECT_NE(error_of("[shape]\nkind = \"sphere\"\nd_eq = 1\n", {"shape.d_eq"})
                .find("expected section.key=value"),
            std::string::npos);
}

TEST_F(CaseFileTest, ResolvedCaseListsEveryKeyAndReadsBack) {
  const Case c =
      CaseFile::load(write("[shape]\nkind = \"sphere\"\nd_eq = 1\n")).validate(demo_schema());
  const std::string resolved = c.resolved_toml();
  EXPECT_NE(resolved.find("aspect_ratio = 1.0"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("spheres = 8"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("# [m] diameter"), std::string::npos) << resolved;
  // The printed case is itself a valid case giving the same values.
  const Case again = CaseFile::load(write(resolved)).validate(demo_schema());
  EXPECT_EQ(again.real("shape.d_eq"), 1.0);
  EXPECT_EQ(again.integer("filling.spheres"), 8);
}

TEST_F(CaseFileTest, MissingFile) {
  EXPECT_THROW(CaseFile::load(dir / "nope.toml"), InputError);
}

}  // namespace
}  // namespace shapeflow

// `shapeflow channel` as a user runs it: a short LES writes its history, profiles and summary;
// a restart continues bit for bit; particles one-way and two-way coupled give the same answer on
// one rank and on two (issue 7: "everything that runs on one rank must give the same answer on
// several"); bad input is refused naming the key before any output.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/hdf5_file.hpp"
#include "tests/cli/cli_fixtures.hpp"
#include "tests/cli/run_command.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

// Marchioli et al. 2008's channel (Re_tau = 150, air) on a very coarse grid, for the driver.
const std::string channel = R"(
[channel]
half_height = 0.02
size = [6.283, 3.1416]
cells = [12, 16, 12]

[flow]
viscosity = 1.57e-5
density = 1.3
friction_velocity = 0.11775

[run]
end_time = 0.06
statistics_start = 0.02
statistics_every = 2
)";

// Spheres of St+ = 5 (45.6 um, 1000 kg/m^3), soft enough that contacts take few sub-steps.
const std::string particles = R"(
[dem]
gravity = [0, 0, 0]
seed = 4

[coupling]
mode = "MODE"

[materials.glass]
youngs_modulus = 1e5
poisson_ratio = 0.3
restitution = 1.0
friction = 0.0

[types.st5]
shape = { kind = "sphere", d_eq = 45.6e-6 }
density = 1000
material = "glass"
count = 150
)";

class ChannelCommand : public ::testing::Test {
 protected:
  std::filesystem::path dir = test::fresh_temp_dir("cli-channel");
  std::string write_case(const std::string& text, const std::string& name = "case.toml") {
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  }
  static nlohmann::json summary(const std::filesystem::path& run) {
    return test::read_summary(run);
  }
  static std::string read(const std::filesystem::path& file) { return test::read_text(file); }
  static std::vector<std::vector<double>> rows(const std::filesystem::path& file) {
    return test::csv_rows(file);
  }
  static std::string with_mode(std::string text, const std::string& mode) {
    text.replace(text.find("MODE"), 4, mode);
    return text;
  }
};

TEST_F(ChannelCommand, LesRunWritesHistoryProfilesAndSummary) {
  const auto out = dir / "les";
  const auto r = test::run("channel " + write_case(channel) + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["mode"], "LES");
  EXPECT_EQ(s["drive"], "pressure_gradient");
  const double dt = s["time_step"].get<double>();
  const long steps = std::lround(0.06 / dt), from = std::lround(0.02 / dt);
  // One sample every second step after the start of the statistics.
  long expected = 0;
  for (long n = from + 1; n <= steps; ++n) expected += n % 2 == 0;
  EXPECT_EQ(s["statistics"]["samples"].get<long>(), expected);
  EXPECT_GT(s["Re_tau"].get<double>(), 50);
  EXPECT_GT(s["bulk_velocity"].get<double>(), 1.0);  // about 15 u_tau
  const auto profile = rows(out / "profiles.csv");
  ASSERT_EQ(profile.size(), 16u);
  // y+ of the first centre from the wall, and the mean velocity zero-free inside.
  EXPECT_NEAR(profile.front()[1], s["first_cell_y_plus"].get<double>(), 1e-3);
  for (const auto& row : profile) EXPECT_GT(row[2], 0);
  EXPECT_GE(rows(out / "history.csv").size(), std::size_t(steps / 10));
  EXPECT_TRUE(std::filesystem::exists(out / "checkpoint.h5"));
  EXPECT_TRUE(std::filesystem::exists(out / "statistics.h5"));
}

TEST_F(ChannelCommand, RestartContinuesBitForBit) {
  // Single phase, and with particles (their state and statistics carried over too).
  for (const std::string& kind : {std::string("fluid"), std::string("particles")}) {
    const std::string c = write_case(
        kind == "fluid" ? channel : channel + with_mode(particles, "one-way"), kind + ".toml");
    const auto straight = dir / (kind + "-straight"), split = dir / (kind + "-split");
    ASSERT_EQ(test::run("channel " + c + " -o " + straight.string()).exit_code, 0);
    const auto first =
        test::run("channel " + c + " -o " + split.string() + " --set run.end_time=0.035");
    ASSERT_EQ(first.exit_code, 0) << first.output;
    const double carried = read_hdf5_attribute(split / "checkpoint.h5", "wall_time");
    EXPECT_GT(carried, 0.0);
    EXPECT_LE(carried, summary(split)["wall_time"].get<double>());
    const auto second = test::run("channel " + c + " -o " + split.string() + " --restart " +
                                  (split / "checkpoint.h5").string());
    ASSERT_EQ(second.exit_code, 0) << second.output;
    // The summary's wall_time is the whole run's (the first part's carried in the checkpoint).
    EXPECT_NEAR(test::wall_time_before_restart(summary(split)), carried, 1e-9 * carried) << kind;
    EXPECT_EQ(summary(straight)["bulk_velocity"].get<double>(),
              summary(split)["bulk_velocity"].get<double>());
    EXPECT_EQ(read(straight / "profiles.csv"), read(split / "profiles.csv")) << kind;
    EXPECT_EQ(read(straight / "history.csv"), read(split / "history.csv")) << kind;
    if (kind == "particles") {
      EXPECT_EQ(read(straight / "particles.csv"), read(split / "particles.csv"));
    }
  }
}

TEST_F(ChannelCommand, ParticlesGiveTheSameAnswerOnOneRankAndOnTwo) {
  for (const std::string mode : {"one-way", "two-way", "four-way"}) {
    // Four-way: a second kind of sphere shot through the first at 1.5 m/s, both 2 mm, so that
    // they meet (some 80 collisions expected from the number density and cross-section).
    const std::string fast = R"(
[types.fast]
shape = { kind = "sphere", d_eq = 2e-3 }
density = 1000
material = "glass"
count = 150
velocity = [1.5, 0, 0]
)";
    const std::string c = write_case(
        channel + with_mode(particles, mode) + (mode == "four-way" ? fast : ""), mode + ".toml");
    const auto one = dir / (mode + "-1"), two = dir / (mode + "-2");
    // One-way with hard walls (rebounds), two-way with soft wall contacts (DEM sub-steps),
    // four-way with hard walls and hard collisions.
    std::string walls;
    if (mode == "one-way") walls = " --set dem.wall_contacts=hard";
    if (mode == "four-way")
      walls =
          " --set dem.wall_contacts=hard --set dem.particle_contacts=hard"
          " --set types.st5.shape.d_eq=2e-3";
    const auto r1 = test::run("channel " + c + " -o " + one.string() + walls);
    ASSERT_EQ(r1.exit_code, 0) << r1.output;
    const auto r2 = test::run_on(2, "channel " + c + " -o " + two.string() + walls);
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    const auto s1 = summary(one), s2 = summary(two);
    EXPECT_EQ(s1["particles"]["count"], mode == "four-way" ? 300 : 150);
    EXPECT_EQ(s2["particles"]["count"], s1["particles"]["count"]);
    if (mode == "four-way") {
      // Every collision with the other rank's particle counted by both halves.
      EXPECT_GT(s1["particles"]["hard_collisions"].get<double>(), 0);
      EXPECT_EQ(s1["particles"]["hard_collisions"], s2["particles"]["hard_collisions"]);
      std::printf("four-way: %g hard collisions\n",
                  s1["particles"]["hard_collisions"].get<double>());
    } else if (mode == "one-way") {
      // Only the Stokes time asks for sub-steps: 20 per response time.
      const double dt = s1["time_step"].get<double>();
      const double tau = s1["particles"]["response_time"].get<double>();
      EXPECT_EQ(s1["particles"]["sub_steps"].get<int>(), int(std::ceil(dt / (tau / 20))));
    } else {
      EXPECT_GT(s1["particles"]["sub_steps"].get<int>(), 1);
    }
    // The Krylov and FFT solves sum in another order on two ranks: agreement to rounding of
    // the solver tolerance, not bits.
    const double u1 = s1["bulk_velocity"].get<double>(), u2 = s2["bulk_velocity"].get<double>();
    EXPECT_NEAR(u1, u2, 1e-9 * u1) << mode;
    const auto p1 = rows(one / "particles.csv"), p2 = rows(two / "particles.csv");
    ASSERT_EQ(p1.size(), p2.size());
    double worst = 0;
    for (std::size_t b = 0; b < p1.size(); ++b)
      for (std::size_t q = 0; q < p1[b].size(); ++q)
        worst = std::max(worst, std::abs(p1[b][q] - p2[b][q]) / (1e-3 + std::abs(p1[b][q])));
    std::printf("%s: bulk velocity %.12g / %.12g, particle statistics differ by %.2e\n",
                mode.c_str(), u1, u2, worst);
    EXPECT_LT(worst, 1e-6) << mode;
  }
}

TEST_F(ChannelCommand, RefusesBadInputBeforeAnyOutput) {
  struct Bad {
    std::string text, key;
  };
  const std::vector<Bad> cases{
      {channel + "\n[flow]\n", "flow"},  // a repeated table: the TOML parser's error
      {std::string(channel).replace(channel.find("friction_velocity"), 17,
                                    "bulk_velocity = 2.0\nfriction_velocity"),
       "flow.bulk_velocity"},
      {std::string(channel).replace(channel.find("cells = [12, 16, 12]"), 20, "cells = [12, 16]"),
       "channel.cells"},
      {std::string(channel).replace(channel.find("statistics_start = 0.02"), 23,
                                    "statistics_start = 0.1"),
       "run.statistics_start"},
      {channel + with_mode(particles, "one-way") + "correlation = \"no-such-law\"\n",
       "types.st5.correlation"},
      {channel + with_mode(particles, "three-way"), "coupling.mode"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto out = dir / ("bad" + std::to_string(k));
    const auto r =
        test::run("channel " + write_case(cases[k].text, "bad.toml") + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(cases[k].key), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << cases[k].key;
  }
}

}  // namespace
}  // namespace shapeflow

// `shapeflow bed` as a user runs it (issue 8): a small bed of the fluidized bed's spheres and a few
// spheroids writes its history, time averages and summary; the time-averaged void fraction holds
// the particles' volume to rounding (issue 8: "total particle volume recovered to rounding; no
// value outside (0, 1]"); a restart continues bit for bit; two ranks give the one rank's answer;
// bad input is refused naming the key before any output.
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

constexpr double width = 0.024, depth = 0.008, height = 0.06;
constexpr int spheres = 300, spheroids = 20;
constexpr double d_sphere = 1.545e-3, d_spheroid = 1.75e-3;

// The bed of van Wachem et al. 2001 cut down to 24 x 8 x 60 mm (studies/fluidized-bed/), soft
// (E = 1 MPa) so that its contacts take few sub-steps.
const std::string bed = R"(
[bed]
size = [0.024, 0.008, 0.06]
cells = [8, 3, 20]
inflow_velocity = 0.9
distributor_nonuniformity = 0.1  # a plate of its own in every test: the same on every rank

[flow]
viscosity = 1.33e-5
density = 1.28

[run]
end_time = 0.05
statistics_start = 0.01
statistics_every = 2

[output]
probe_height = 0.015
history_every = 2

[dem]
seed = 3

[materials.beads]
youngs_modulus = 1e6
poisson_ratio = 0.33
restitution = 0.9
friction = 0.3

[types.beads]
shape = { kind = "sphere", d_eq = 1.545e-3 }
density = 1150
material = "beads"
count = 300
region_upper = [0.024, 0.008, 0.03]

[types.ellipsoids]
shape = { kind = "spheroid", d_eq = 1.75e-3, aspect_ratio = 2.5 }
spheres = 4
density = 1150
material = "beads"
count = 20
region_lower = [0, 0, 0.03]
region_upper = [0.024, 0.008, 0.055]
)";

class BedCommand : public ::testing::Test {
 protected:
  std::filesystem::path dir = test::fresh_temp_dir("cli-bed");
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
};

TEST_F(BedCommand, WritesHistoryAveragesAndSummaryAndKeepsTheParticlesVolume) {
  const auto out = dir / "bed";
  const auto r = test::run("bed " + write_case(bed) + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["particles"]["count"], spheres + spheroids);
  EXPECT_EQ(s["particles"]["coupling"], "four-way");
  EXPECT_EQ(s["particles"]["voidage_law"], "di-felice1994");
  const double dt = s["time_step"].get<double>();
  const long steps = std::lround(0.05 / dt);
  EXPECT_EQ(rows(out / "history.csv").size(), std::size_t(steps / 2));
  long expected = 0;  // a sample every second step after the statistics' start
  for (long n = std::lround(0.01 / dt) + 1; n <= steps; ++n) expected += n % 2 == 0;
  EXPECT_EQ(s["statistics"]["samples"].get<long>(), expected);
  for (const char* f : {"statistics.h5", "particles.xmf", "checkpoint.h5", "orientation.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;

  // Every sample's void fraction holds the particles' volume (the kernel mirrored at the walls,
  // the weights summing to one): so does their average, to rounding, unless a cell was clamped.
  ASSERT_EQ(s["particles"]["voidage_cells_clamped"].get<long>(), 0);
  const auto profile = rows(out / "voidage_profile.csv");
  ASSERT_EQ(profile.size(), 20u);
  double solid = 0;
  for (const auto& row : profile) {
    EXPECT_GT(row[1], 0);
    EXPECT_LE(row[1], 1);
    solid += (1 - row[1]) * width * depth * (height / 20);
  }
  const double volume =
      spheres * M_PI * std::pow(d_sphere, 3) / 6 + spheroids * M_PI * std::pow(d_spheroid, 3) / 6;
  EXPECT_NEAR(solid / volume, 1.0, 1e-9);

  // The spheroids' axes: a probability density over |cos| that integrates to one.
  double integral = 0;
  for (const auto& row : rows(out / "orientation.csv")) integral += row[1] / 10;
  EXPECT_NEAR(integral, 1.0, 1e-9);  // printed to ten digits
  const double mean_cos_z = s["orientation"]["mean_abs_cos_z"].get<double>();
  EXPECT_GT(mean_cos_z, 0);
  EXPECT_LT(mean_cos_z, 1);
  EXPECT_NEAR(s["orientation"]["elongated_per_sample"].get<double>(), spheroids, 1e-12);
  // The bed's weight over the distributor, Pa: the particles' mass less their buoyancy.
  const double weight = volume * (1150 - 1.28) * 9.81 / (width * depth);
  EXPECT_NEAR(s["weight_per_area"].get<double>(), weight, 1e-9 * weight);
}

TEST_F(BedCommand, RestartContinuesBitForBit) {
  const std::string c = write_case(bed);
  const auto straight = dir / "straight", split = dir / "split";
  ASSERT_EQ(test::run("bed " + c + " -o " + straight.string()).exit_code, 0);
  const auto first = test::run("bed " + c + " -o " + split.string() + " --set run.end_time=0.03");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const double carried = read_hdf5_attribute(split / "checkpoint.h5", "wall_time");
  EXPECT_GT(carried, 0.0);
  EXPECT_LE(carried, summary(split)["wall_time"].get<double>());
  // As if the first part had been stopped: its history never renamed from its partial file.
  std::filesystem::rename(split / "history.csv", split / ".history.csv.partial");
  const auto second = test::run("bed " + c + " -o " + split.string() + " --restart " +
                                (split / "checkpoint.h5").string());
  ASSERT_EQ(second.exit_code, 0) << second.output;
  // The summary's wall_time is the whole run's (the first part's carried in the checkpoint).
  EXPECT_NEAR(test::wall_time_before_restart(summary(split)), carried, 1e-9 * carried);
  for (const char* f : {"history.csv", "voidage_profile.csv", "orientation.csv"})
    EXPECT_EQ(read(straight / f), read(split / f)) << f;
  // The particle snapshots continue the first part's series instead of writing over it.
  EXPECT_NEAR(read_hdf5_attribute(split / "particles_000000.h5", "time"), 0.03, 1e-9);
  EXPECT_NEAR(read_hdf5_attribute(split / "particles_000001.h5", "time"), 0.05, 1e-9);
  // The restarted run's window sums come back from history.csv's ten printed digits.
  const double p1 = summary(straight)["probe_pressure_mean"].get<double>(),
               p2 = summary(split)["probe_pressure_mean"].get<double>();
  EXPECT_NEAR(p2, p1, 1e-9 * std::abs(p1));
}

// A history the restart cannot read back (a line cut or edited) is refused, naming the file,
// before the run writes anything.
TEST_F(BedCommand, ARestartRefusesAHistoryItCannotRead) {
  const std::string c = write_case(bed);
  const auto run = dir / "cut";
  ASSERT_EQ(test::run("bed " + c + " -o " + run.string() + " --set run.end_time=0.02").exit_code,
            0);
  const std::string history = read(run / "history.csv");
  for (const auto& [damaged, message] :
       {std::pair{history.substr(0, history.find('\n', history.find('\n') + 1) + 1) + "x,1,2\n",
                  std::string("does not start with a time")},
        std::pair{history.substr(0, history.find('\n') + 1) + "0.0001,1.5,oops,0.05\n",
                  std::string("'oops', not a number")}}) {
    std::ofstream(run / "history.csv") << damaged;
    const auto r = test::run("bed " + c + " -o " + run.string() + " --restart " +
                             (run / "checkpoint.h5").string() + " --set run.end_time=0.03");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find((run / "history.csv").string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(run / ".history.csv.partial"));
  }
}

// A checkpoint written before a key existed (here coupling.volume_averaged_model: its case text
// lacks the line) restarts when the run keeps the key's default, the behaviour of the code that
// wrote it, and is refused as another case when the run changes it.
TEST_F(BedCommand, RestartsACheckpointFromBeforeAKeyAtItsDefaultOnly) {
  const std::string c = write_case(bed);
  const auto run = dir / "older";
  ASSERT_EQ(test::run("bed " + c + " -o " + run.string() + " --set run.end_time=0.02").exit_code,
            0);
  const auto checkpoint = run / "checkpoint.h5";
  std::string older = read_hdf5_string_attribute(checkpoint, "case");
  const auto at = older.find("volume_averaged_model = ");
  ASSERT_NE(at, std::string::npos);
  older.erase(at, older.find('\n', at) + 1 - at);
  test::rewrite_string_attribute(checkpoint, "case", older);

  const auto changed = test::run("bed " + c + " -o " + (dir / "b").string() + " --restart " +
                                 checkpoint.string() + " --set coupling.volume_averaged_model=B");
  EXPECT_NE(changed.exit_code, 0);
  EXPECT_NE(changed.output.find("the checkpoint is of another case"), std::string::npos)
      << changed.output;
  const auto kept = test::run("bed " + c + " -o " + (dir / "a").string() + " --restart " +
                              checkpoint.string() + " --set run.end_time=0.03");
  EXPECT_EQ(kept.exit_code, 0) << kept.output;
}

TEST_F(BedCommand, GivesTheSameAnswerOnOneRankAndOnTwo) {
  const std::string c = write_case(bed);
  const auto one = dir / "one", two = dir / "two";
  const auto r1 = test::run("bed " + c + " -o " + one.string());
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  // One above the other (PETSc's choice for this tall box) and side by side (the studies').
  for (const std::string layout : {"[0,0,0]", "[2,1,1]"}) {
    const auto r2 =
        test::run_on(2, "bed " + c + " -o " + two.string() + " --set bed.processors=" + layout);
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    // The pressure solve's Krylov sums run in another order on two ranks: agreement to the
    // solver's tolerance, not bits; the particles follow (no collision is near a tie this early).
    const auto h1 = rows(one / "history.csv"), h2 = rows(two / "history.csv");
    ASSERT_EQ(h1.size(), h2.size());
    double pressure = 0, bed_height = 0, gas = 0;
    for (std::size_t n = 0; n < h1.size(); ++n) {
      pressure = std::max(pressure, std::abs(h1[n][1] - h2[n][1]) / (1 + std::abs(h1[n][1])));
      bed_height = std::max(bed_height, std::abs(h1[n][4] - h2[n][4]));
      gas = std::max(gas, std::abs(h1[n][12] - h2[n][12]) / (1 + std::abs(h1[n][12])));
    }
    std::printf(
        "1 against 2 ranks %s: probe pressure %.2e (relative), mean height %.2e m, the gas's "
        "share of the momentum balance %.2e (relative)\n",
        layout.c_str(), pressure, bed_height, gas);
    EXPECT_LT(pressure, 1e-6) << layout;
    EXPECT_LT(bed_height, 1e-9) << layout;
    EXPECT_LT(gas, 1e-6) << layout;
  }
}

TEST_F(BedCommand, RefusesBadInputBeforeAnyOutput) {
  struct Bad {
    std::string text, key;
  };
  auto replace = [](std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
  };
  const std::vector<Bad> cases{
      {replace(bed, "inflow_velocity = 0.9", "inflow_velocity = -0.9"), "bed.inflow_velocity"},
      {replace(bed, "inflow_velocity = 0.9", "inflow_velocty = 0.9"), "bed.inflow_velocty"},
      {replace(bed, "cells = [8, 3, 20]", "cells = [8, 1, 20]"), "bed.cells"},
      {replace(bed, "cells = [8, 3, 20]", "cells = [8, 3, 20]\nprocessors = [3, 1, 1]"),
       "bed.processors"},
      {replace(bed, "seed = 3", "gravity = [9.81, 0, 0]"), "dem.gravity"},
      {replace(bed, "density = 1.28", "density = 1.28\nupwinding = 2"), "flow.upwinding"},
      {replace(bed, "nonuniformity = 0.1", "nonuniformity = 0.7"), "bed.distributor_nonuniformity"},
      {bed + "\n[coupling]\nvoidage_law = \"no-such-law\"\n", "coupling.voidage_law"},
      {bed + "\n[coupling]\nmode = \"one-way\"\n", "coupling.mode"},
      {bed + "\n[coupling]\npressure_force = \"kernal\"\n", "coupling.pressure_force"},
      {bed + "\n[coupling]\nvolume_averaged_model = \"B\"\npressure_force = \"kernel\"\n",
       "coupling.pressure_force"},
      {replace(bed, "probe_height = 0.015", "probe_height = 0.2"), "output.probe_height"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto out = dir / ("bad" + std::to_string(k));
    const auto r =
        test::run("bed " + write_case(cases[k].text, "bad.toml") + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(cases[k].key), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << cases[k].key;
  }
}

}  // namespace
}  // namespace shapeflow

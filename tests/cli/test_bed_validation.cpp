// A fluidized bed carries its weight (issue 8's application, the momentum balance every
// fluidized-bed measurement rests on): above minimum fluidization the gas carries the bed, and
// the mean pressure drop over it is its weight less its buoyancy per area of the distributor
// (Kunii & Levenspiel 1991, Fluidization Engineering, ch. 3), less what the walls carry; and the
// bed stands higher than packed. The demo's slice of the bed of studies/fluidized-bed/: 2,000
// beads of 1.545 mm in 30 x 8 x 150 mm, air at 0.9 m/s (1.8 U_mf by Wen & Yu), 0.6 s, averages
// over the last 0.3 s (a minute on one core); model A with its pressure-gradient force
// interpolated (the case's) and through the kernel (coupling.pressure_force = "kernel").
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/hdf5_file.hpp"
#include "tests/cli/run_command.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

class BedValidation : public testing::TestWithParam<std::string> {};

TEST_P(BedValidation, AFluidizedBedCarriesItsWeight) {
  const std::string form = GetParam();
  const auto dir = test::fresh_temp_dir("bed-validation-" + form);
  const std::string study = std::string(SHAPEFLOW_SOURCE_DIR) + "/studies/fluidized-bed/";
  const auto r = test::run(
      "bed " + study + "spheres.toml -o " + (dir / "bed").string() +
      " --set 'bed.size=[0.03,0.008,0.15]' --set 'bed.cells=[10,3,50]' --set run.end_time=0.6"
      " --set run.statistics_start=0.3 --set output.probe_height=0.015"
      " --set output.checkpoint_every=0 --set output.fields_every=0"
      " --set types.beads.count=2000 --set 'types.beads.region_upper=[0.03,0.008,0.1]'"
      " --set coupling.pressure_force=" +
      form);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = nlohmann::json::parse(std::ifstream(dir / "bed" / "summary.json"));
  const double carried = s["pressure_drop_over_weight"].get<double>();
  const double height = s["bed_height_mean"].get<double>();
  // Packed at a solid fraction of 0.6 (random close packing 0.64, loose 0.55), 2,000 beads stand
  // 26.8 mm high.
  const double packed = 2000 * M_PI * std::pow(1.545e-3, 3) / 6 / (0.03 * 0.008 * 0.6);
  std::printf(
      "pressure drop %.3f of the weight; bed height %.1f mm (packed %.1f mm); probe %.1f "
      "+- %.1f Pa\n",
      carried, 1e3 * height, 1e3 * packed, s["probe_pressure_mean"].get<double>(),
      s["probe_pressure_std"].get<double>());
  // The particles' momentum balance (coupling/bed_momentum_balance.hpp): the gas's share is
  // what the walls and the particles' acceleration leave of the weight. Fluidised, the gas
  // carries the bed, but for what the distributor holds (a few beads) and what the walls'
  // friction takes or adds: it brakes the packets the gas pushes up
  // (studies/fluidized-bed/investigations.md, "Who carries the bed"), 4% of the weight in this
  // slice. 5%, on the gas's share: the pressure drop is that share (below), not the weight.
  const auto& balance = s["momentum_balance"];
  const double weight = s["weight_per_area"].get<double>();
  const double gas = balance["carried_by_gas"].get<double>();
  const auto z = read_hdf5_dataset(dir / "bed" / "particles_000000.h5", "/position").values;
  double lowest = 0;
  for (std::size_t i = 2; i < z.size(); i += 3) lowest += z[i] < 0.003;
  lowest /= double(z.size() / 3);
  std::printf(
      "momentum balance, shares of the weight: gas %.4f (pressure drop %.4f; beads in the lowest "
      "cells %.4f), side walls %.4f, front and back %.4f, distributor %.4f, acceleration %.4f\n",
      gas / weight, carried, lowest, balance["carried_by_walls_x"].get<double>() / weight,
      balance["carried_by_walls_y"].get<double>() / weight,
      balance["carried_by_walls_z"].get<double>() / weight,
      balance["particle_acceleration"].get<double>() / weight);
  EXPECT_NEAR(gas / weight, 1.0, 0.05);
  // The pressure drop measures the same share from the gas's side. The two agree when the
  // loads' reactions go into the gas (Newton's third law between the phases), but for the beads
  // in the lowest cells (3 mm): their reactions' weights on the distributor's prescribed inflow
  // go to the next faces up, and below those cells' centres the pressure is the line the beads
  // there feel (model A; coupling/bed_statistics.cpp), not a solved one. So the pressure drop
  // misses the gas's share by at most the weight of those beads (a bead's gas force about its
  // weight), counted in the final snapshot. Through the kernel the particles' pressure force is
  // what the gas's pressure loses, exactly (coupling/kernel_pressure_gradient.hpp): the two
  // differ by the time averages of an unsteady bed alone, held to 1% (the minimum-fluidization
  // test's plateau: 0.5%, in model B too; measured here 0.3%).
  const double tolerance = form == "kernel" ? 0.01 : lowest;
  EXPECT_NEAR(s["pressure_drop_mean"].get<double>(), gas, tolerance * weight);
  EXPECT_GT(height, packed);  // expanded, bubbling
  EXPECT_GT(s["probe_pressure_std"].get<double>(), 0.05 * s["probe_pressure_mean"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(PressureForces, BedValidation, testing::Values("interpolated", "kernel"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace shapeflow

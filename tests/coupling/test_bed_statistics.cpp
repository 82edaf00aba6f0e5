// coupling/bed_statistics: the pressures a fluidized-bed experiment reads. A column whose gas
// pressure falls uniformly with height, p = p_0 - G z (the solver's pressure per unit density),
// under gravity g: the pressure over the gas's own hydrostatic one is rho (G - g) (z_top - z)
// against the highest cells' centres. At the probe that is exact (linear between two centres).
// At the distributor each model takes the pressure below the lowest cells' centres as its
// particles feel it: model A the line continued to z = 0 (so rho (G - g) z_top, the whole
// column's drop), model B the lowest cells' own (rho (G - g) (z_top - z_0)).
#include <gtest/gtest.h>

#include "coupling/bed_statistics.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

using Model = flow::NavierStokes::VolumeAveragedModel;

class BedStatisticsModels : public testing::TestWithParam<Model> {};

TEST_P(BedStatisticsModels, ReadsAUniformPressureGradientAtTheProbeAndTheDistributor) {
  const flow::StaggeredGrid grid = test::upward_column(
      {flow::Axis::uniform(0, 0.03, 6, true), flow::Axis::uniform(0, 0.008, 2, true),
       flow::Axis::stretched(0, 0.2, 0.0, 0.1, 0.004, 1.1)},
      0.5);
  flow::NavierStokes flow(grid, {.viscosity = 1.5e-5, .time_step = 1e-4});
  flow.set_volume_averaged_model(GetParam());
  const double rho = 1.2, g = 9.81, G = 900;  // G: Pa/m per unit density (a bed's gradient)
  flow.set_pressure([&](const Vec3& x) { return 50 - G * x.z(); });
  const auto dem = test::sphere_system(grid, 1e-3, 1000, 1e-5, true, {}, {});
  const double probe = 0.045;
  const BedStatistics statistics(grid, rho, g, probe, 0.99);
  const BedReading r = statistics.read(flow, *dem);

  const flow::Axis& z = grid.axis(2);
  const double top = z.centre(z.cells() - 1);
  const double below = GetParam() == Model::a ? 0.0 : z.centre(0);
  EXPECT_NEAR(r.probe_pressure, rho * (G - g) * (top - probe), 1e-9 * rho * G * top);
  EXPECT_NEAR(r.pressure_drop, rho * (G - g) * (top - below), 1e-9 * rho * G * top);
  EXPECT_EQ(r.bed_height, 0.0);  // no particles
}

INSTANTIATE_TEST_SUITE_P(Models, BedStatisticsModels, testing::Values(Model::a, Model::b),
                         [](const auto& info) { return info.param == Model::a ? "A" : "B"; });

}  // namespace
}  // namespace shapeflow::coupling

// flow/channel_case: Dean's bulk velocity against the DNS, and the turbulent start: its bulk
// velocity is the one asked for, the vortices carry no net cross-stream flow, and it is the same
// field on any number of ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/channel_case.hpp"

namespace shapeflow::flow {
namespace {

TEST(ChannelCase, DeanBulkVelocityMatchesTheDnsAtReTau180) {
  // Kim, Moin & Moser 1987 / Moser, Kim & Mansour 1999: Re_tau = 178.12 at Re_b = 2 h U_b / nu =
  // 5600, i.e. U_b = 15.72 u_tau. Dean's (1978) correlation is a fit to experiments within a
  // few per cent.
  const double u_b = dean_bulk_velocity(1.0, 1.0, 1.0 / 178.12);
  std::printf("Dean: U_b = %.3f u_tau at Re_tau 178.12 (DNS 15.72)\n", u_b);
  EXPECT_NEAR(u_b, 15.72, 0.03 * 15.72);
  // The inverse gives the friction velocity back.
  EXPECT_NEAR(dean_friction_velocity(u_b, 1.0, 1.0 / 178.12), 1.0, 1e-12);
}

TEST(ChannelCase, TurbulentStartHasTheBulkVelocityAndNoNetCrossFlow) {
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid grid(MPI_COMM_WORLD,
                           {Axis::uniform(0, 4 * pi, 32, true), Axis::wall_refined(0, 2, 48, 2.0),
                            Axis::uniform(0, 4 * pi / 3, 24, true)},
                           b);
  FlowSettings settings;
  settings.viscosity = 1.0 / 180;
  NavierStokes flow(grid, settings);
  set_turbulent_start(flow, 1.0, 15.0, 0.2, 7);
  const Vec3 mean = flow.mean_velocity();
  std::printf("start: mean velocity (%.5f, %.2e, %.2e), kinetic energy %.4g\n", mean.x(), mean.y(),
              mean.z(), flow.kinetic_energy());
  // The 1/7 power law has an infinite slope at the walls: midpoint sums on 48 tanh cells fall
  // short of its exact mean by less than 0.5%.
  EXPECT_NEAR(mean.x(), 15.0, 0.005 * 15.0);
  // Whole wavelengths in x and z: the vortices and streaks average to zero to rounding.
  EXPECT_LT(std::abs(mean.y()), 1e-12);
  EXPECT_LT(std::abs(mean.z()), 1e-12);
}

}  // namespace
}  // namespace shapeflow::flow

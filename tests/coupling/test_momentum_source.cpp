// coupling/momentum_source: two-way coupling's reaction on the fluid. Newton's third law to
// rounding (what the particles lose the fluid gains, also next to walls and across ranks), and
// spreading as the adjoint of interpolation (the power the fluid spends on the particles equals
// what they give back), for both schemes (issue 7).
#include <gtest/gtest.h>

#include <random>

#include "coupling/grid_fluid.hpp"
#include "coupling/momentum_source.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

flow::StaggeredGrid channel_grid() {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = flow::BoundaryCondition::wall();
  return flow::StaggeredGrid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 2, 8, true), flow::Axis::stretched(0, 1, 0.3, 0.7, 0.08, 1.2),
       flow::Axis::uniform(0, 1, 6, true)},
      b);
}

using test::in_my_cells;

class MomentumSourceTest : public testing::TestWithParam<std::string> {};

TEST_P(MomentumSourceTest, WhatTheParticlesLoseTheFluidGains) {
  const auto grid = channel_grid();
  const auto scheme = make_interpolation(GetParam());
  MomentumSource source(grid, 1.2);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0, 1), f(-1, 1);
  Vec3 on_particles = Vec3::Zero();
  for (int n = 0; n < 300; ++n) {  // every rank draws the same particles and adds its own
    const Vec3 x(2 * u(random), u(random), u(random)), force(f(random), f(random), f(random));
    if (!in_my_cells(grid, x)) continue;
    source.add_reaction(*scheme, x, force);
    on_particles += force;
  }
  MPI_Allreduce(MPI_IN_PLACE, on_particles.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  source.assemble();
  const Vec3 on_fluid = source.total_force();
  EXPECT_LT((on_fluid + on_particles).norm(), 1e-12 * on_particles.norm())
      << on_fluid.transpose() << " vs " << on_particles.transpose();
}

TEST_P(MomentumSourceTest, SpreadingIsTheAdjointOfInterpolation) {
  const auto grid = channel_grid();
  const auto scheme = make_interpolation(GetParam());
  flow::NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  flow.set_velocity([](const Vec3& x) {
    return Vec3(std::sin(3 * x.x()) * x.y() * (1 - x.y()),
                0.3 * std::cos(2 * x.z()) * x.y() * (1 - x.y()), x.y() * (1 - x.y()) * (1 + x.x()));
  });
  const double density = 1.2;
  const GridFluid fluid(flow, *scheme, density);
  MomentumSource source(grid, density);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> u(0, 1), f(-1, 1);
  double particle_power = 0;  // sum_p F_p . u(x_p): the fluid's power on the particles
  for (int n = 0; n < 300; ++n) {
    // Two cells from the walls: no weight is moved off a prescribed value there.
    const Vec3 x(2 * u(random), 0.25 + 0.5 * u(random), u(random)),
        force(f(random), f(random), f(random));
    if (!in_my_cells(grid, x)) continue;
    source.add_reaction(*scheme, x, force);
    particle_power += force.dot(fluid.at(x).velocity);
  }
  source.assemble();
  double fluid_power = 0;  // sum over the unknowns of rho a V u: the particles' power on the fluid
  const flow::IndexRange& o = grid.owned();
  for (int c = 0; c < 3; ++c) {
    flow::OwnedField a(grid.dm(), source.acceleration(c)), v(grid.dm(), flow.velocity(c));
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i)
          fluid_power += density * a(i, j, k) * v(i, j, k) * grid.control_width(c, 0, i) *
                         grid.control_width(c, 1, j) * grid.control_width(c, 2, k);
  }
  MPI_Allreduce(MPI_IN_PLACE, &particle_power, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &fluid_power, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_NEAR(fluid_power, -particle_power, 1e-12 * std::abs(particle_power));
}

INSTANTIATE_TEST_SUITE_P(Schemes, MomentumSourceTest, testing::Values("trilinear", "triquadratic"));

}  // namespace
}  // namespace shapeflow::coupling

// coupling/grid_fluid: the fluid at particles from a flow solver's fields, next to walls: a
// quadratic channel profile and its gradient, vorticity and pressure gradient are recovered
// exactly by the 27-point scheme, and a uniform pressure gradient up to the walls by both
// schemes, on one rank and split over two (the same values).
#include <gtest/gtest.h>

#include <random>

#include "core/runtime/runtime.hpp"
#include "coupling/grid_fluid.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

TEST(GridFluid, RecoversAQuadraticChannelFlowItsGradientsAndThePressureGradient) {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = flow::BoundaryCondition::wall();
  const flow::StaggeredGrid grid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 2, 8, true), flow::Axis::stretched(0, 1, 0.3, 0.7, 0.08, 1.2),
       flow::Axis::uniform(0, 1, 6, true)},
      b);
  flow::NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  // Zero at the walls, quadratic in y: the scheme's polynomial holds it exactly.
  flow.set_velocity(
      [](const Vec3& x) { return Vec3(4 * x.y() * (1 - x.y()), 0, 2 * x.y() * (1 - x.y())); });
  flow.set_pressure([](const Vec3& x) { return 1 + 2 * x.y() * x.y() - x.y(); });
  const double density = 1.2;
  const auto scheme = make_interpolation("triquadratic");
  const GridFluid fluid(flow, *scheme, density);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0, worst_pressure = 0;
  int checked = 0;
  for (int n = 0; n < 400; ++n) {
    const Vec3 x(2 * u(random), u(random), u(random));
    if (!test::in_my_cells(grid, x)) continue;
    ++checked;
    const FluidAtParticle f = fluid.at(x);
    const double y = x.y(), s = 1 - 2 * y;
    worst = std::max({worst, (f.velocity - Vec3(4 * y * (1 - y), 0, 2 * y * (1 - y))).norm(),
                      std::abs(f.velocity_gradient(0, 1) - 4 * s),
                      std::abs(f.velocity_gradient(2, 1) - 2 * s),
                      (f.vorticity - Vec3(2 * s, 0, -4 * s)).norm()});
    // The pressure's ghosts beyond a wall continue the first two cells' line: a quadratic is
    // exact from the second cell centre on.
    if (y > 0.2 && y < 0.8)
      worst_pressure =
          std::max(worst_pressure, (f.pressure_gradient - density * Vec3(0, 4 * y - 1, 0)).norm());
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_pressure, 1e-12);
}

// Across a bed's lowest cells the gas's pressure falls uniformly (Ergun's gradient through the
// packing), down to the distributor: the beads there feel it as those above do. With the flow
// solver's zero-gradient ghosts the gradient vanished between the wall and the first cell
// centre. A pressure linear in every direction, on a grid walled in two directions (stretched in
// one): its gradient exact at every point, by either scheme.
TEST(GridFluid, RecoversAUniformPressureGradientUpToTheWalls) {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = flow::BoundaryCondition::wall();
  b.side[2][0] = flow::BoundaryCondition::inflow(Vec3(0, 0, 0.3));
  b.side[2][1] = flow::BoundaryCondition::outflow(Vec3(0, 0, 0.3));
  const flow::StaggeredGrid grid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 2, 8, true), flow::Axis::stretched(0, 1, 0.3, 0.7, 0.08, 1.2),
       flow::Axis::uniform(0, 1, 6, false)},
      b);
  flow::NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  const Vec3 gradient(0, -2.5, -7);  // per unit density
  flow.set_pressure([&](const Vec3& x) { return 4 + gradient.dot(x); });
  const double density = 1.2;
  for (const std::string name : {"trilinear", "triquadratic"}) {
    const auto scheme = make_interpolation(name);
    const GridFluid fluid(flow, *scheme, density);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0, nearest_wall = 1;
    int checked = 0;
    for (int n = 0; n < 400; ++n) {
      const Vec3 x(2 * u(random), u(random), u(random));
      if (!test::in_my_cells(grid, x)) continue;
      ++checked;
      nearest_wall = std::min({nearest_wall, x.y(), 1 - x.y(), x.z(), 1 - x.z()});
      worst = std::max(worst, (fluid.at(x).pressure_gradient - density * gradient).norm());
    }
    EXPECT_GT(checked, 50) << name;
    EXPECT_LT(nearest_wall, 0.02) << name;  // points between a wall and its first cell centre
    EXPECT_LT(worst, 1e-11 * density * gradient.norm()) << name;
  }
}

// In volume-averaged flow a side's velocity is the superficial flux (the continuity takes eps = 1
// there), the faces inside the gas's interstitial speed. A uniform stream through a uniform
// packing, eps = 0.5, from a distributor at U = 0.3 m/s: the gas moves at U / eps = 0.6 m/s
// everywhere, up to the plate and the outflow. Without the side's division by the voidage of the
// cell next to it the beads in the lowest cells saw 0.3 to 0.6 m/s.
TEST(GridFluid, GivesTheInterstitialVelocityUpToADistributor) {
  const double superficial = 0.3, voidage = 0.5;
  const flow::StaggeredGrid grid =
      test::upward_column({flow::Axis::uniform(0, 1, 4, true), flow::Axis::uniform(0, 1, 4, true),
                           flow::Axis::stretched(0, 1, 0.3, 0.7, 0.08, 1.2)},
                          superficial);
  flow::NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  // The sides hold the flux (set_velocity gives boundary faces the side's value).
  flow.set_velocity([&](const Vec3&) { return Vec3(0, 0, superficial / voidage); });
  PetscHandle<Vec, VecDestroy> eps;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), eps.out()));
  PETSC_CHECK(VecSet(eps, voidage));
  for (const std::string name : {"trilinear", "triquadratic"}) {
    const auto scheme = make_interpolation(name);
    const GridFluid fluid(flow, *scheme, 1.2, eps);
    double worst = 0, nearest_side = 1;
    const auto& owned = grid.owned();
    // A line up through this rank's cells, from its lowest face to just below its highest.
    auto owned_at = [&](int d, double t) {
      const flow::Axis& a = grid.axis(d);
      return a.face(owned.begin[d]) + (a.face(owned.end[d]) - a.face(owned.begin[d])) * t;
    };
    for (int n = 0; n <= 100; ++n) {
      const Vec3 x(owned_at(0, 0.37), owned_at(1, 0.61), owned_at(2, 0.999 * n / 100.0));
      nearest_side = std::min({nearest_side, x.z(), 1 - x.z()});
      const FluidAtParticle f = fluid.at(x);
      worst = std::max(worst, (f.velocity - Vec3(0, 0, superficial / voidage)).norm());
      EXPECT_DOUBLE_EQ(f.voidage, voidage);
    }
    EXPECT_LT(nearest_side, 0.011) << name;
    EXPECT_LT(worst, 1e-12) << name;
  }
}

}  // namespace
}  // namespace shapeflow::coupling

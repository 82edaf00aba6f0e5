// coupling/grid_fluid: the fluid at particles from a flow solver's fields, next to walls: a
// quadratic channel profile and its gradient, vorticity and pressure gradient are recovered
// exactly by the 27-point scheme, on one rank and split over two (the same values).
#include <gtest/gtest.h>

#include <random>

#include "core/runtime/runtime.hpp"
#include "coupling/grid_fluid.hpp"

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
  const auto& owned = grid.owned();
  for (int n = 0; n < 400; ++n) {
    const Vec3 x(2 * u(random), u(random), u(random));
    // Only points in this rank's cells.
    bool mine = true;
    for (int d = 0; d < 3; ++d)
      mine &= x(d) >= grid.axis(d).face(owned.begin[d]) && x(d) < grid.axis(d).face(owned.end[d]);
    if (!mine) continue;
    ++checked;
    const FluidAtParticle f = fluid.at(x);
    const double y = x.y(), s = 1 - 2 * y;
    worst = std::max({worst, (f.velocity - Vec3(4 * y * (1 - y), 0, 2 * y * (1 - y))).norm(),
                      std::abs(f.velocity_gradient(0, 1) - 4 * s),
                      std::abs(f.velocity_gradient(2, 1) - 2 * s),
                      (f.vorticity - Vec3(2 * s, 0, -4 * s)).norm()});
    // The pressure's ghosts beyond a wall repeat the first cell (zero gradient): exact from the
    // second cell centre on.
    if (y > 0.2 && y < 0.8)
      worst_pressure =
          std::max(worst_pressure, (f.pressure_gradient - density * Vec3(0, 4 * y - 1, 0)).norm());
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_pressure, 1e-12);
}

}  // namespace
}  // namespace shapeflow::coupling

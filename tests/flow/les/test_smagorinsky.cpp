// flow/les: Smagorinsky's eddy viscosity with Van Driest damping (paper eqs 17 to 19) and the
// divergence of the sub-grid stress, against exact values: in Couette flow u = S y the friction
// velocity is sqrt(nu S) at both walls and nu_SGS = (C Delta (1 - exp(-y+/A+)))^2 S at every cell;
// with a constant eddy viscosity the stress divergence of a divergence-free field is
// nu_t laplacian(u), to second order.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/grid_loops.hpp"
#include "flow/les/smagorinsky.hpp"
#include "flow/les/subgrid_stress.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {
namespace {

struct Ghosted {  // the velocity's local copies with their boundary ghosts
  Ghosted(const NavierStokes& flow) {
    for (int c = 0; c < 3; ++c) {
      field[c] = std::make_unique<LocalField>(flow.grid().dm(), flow.velocity(c));
      flow.fill_boundary_ghosts(c, *field[c]);
      view[c] = field[c].get();
    }
  }
  std::array<std::unique_ptr<LocalField>, 3> field;
  VelocityView view{};
};

TEST(Smagorinsky, CouetteFlowHasTheExactFrictionVelocityAndDampedEddyViscosity) {
  const double shear = 2.0, nu = 1e-3;
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = BoundaryCondition::wall();
  b.side[1][1] = BoundaryCondition::wall(Vec3(shear, 0, 0));
  const StaggeredGrid grid(
      MPI_COMM_WORLD,
      {Axis::uniform(0, 1, 6, true), Axis::stretched(0, 1, 0.3, 0.7, 0.05, 1.2),
       Axis::uniform(0, 0.5, 4, true)},
      b);
  FlowSettings settings{.viscosity = nu, .time_step = 1e-3};
  settings.subgrid.model = "smagorinsky";
  NavierStokes flow(grid, settings);
  flow.set_velocity([&](const Vec3& x) { return Vec3(shear * x.y(), 0, 0); });
  const Ghosted u(flow);
  Smagorinsky model(settings.subgrid);
  PetscVecHandle nu_t;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), nu_t.out()));
  model.eddy_viscosity(grid, u.view, nu, nu_t);
  const double u_tau = std::sqrt(nu * shear);
  EXPECT_NEAR(model.friction_velocities()[1][0], u_tau, 1e-12 * u_tau);
  EXPECT_NEAR(model.friction_velocities()[1][1], u_tau, 1e-12 * u_tau);
  EXPECT_EQ(model.friction_velocities()[0][0], 0.0);  // periodic: no wall
  OwnedField values(grid.dm(), nu_t);
  double worst = 0;
  for_owned(grid, [&](const std::array<int, 3>& n) {
    const double y = grid.axis(1).centre(n[1]);
    const double delta =
        std::cbrt(grid.axis(0).width(n[0]) * grid.axis(1).width(n[1]) * grid.axis(2).width(n[2]));
    const double y_plus = std::min(y, 1 - y) * u_tau / nu;
    const double length = 0.1 * delta * (1 - std::exp(-y_plus / 25));  // eq 18
    const double expected = length * length * shear;                   // eqs 17, 19: |S| = S
    worst = std::max(worst, std::abs(values(n[0], n[1], n[2]) - expected) / expected);
  });
  EXPECT_LT(worst, 1e-12);
}

// Largest |D_c / V - nu_t laplacian(u_c)| over the unknowns of a Taylor-Green field, relative to
// the largest nu_t laplacian, on a periodic box of n cells.
double stress_divergence_error(int n) {
  const StaggeredGrid grid(MPI_COMM_WORLD,
                           {Axis::uniform(0, 2 * pi, n, true), Axis::uniform(0, 2 * pi, n, true),
                            Axis::uniform(0, 2 * pi, n, true)},
                           Boundaries::all_periodic());
  NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  const auto taylor_green = [](const Vec3& x) {
    return Vec3(std::sin(x.x()) * std::cos(x.y()) * std::cos(x.z()),
                -std::cos(x.x()) * std::sin(x.y()) * std::cos(x.z()), 0);
  };
  flow.set_velocity(taylor_green);
  const Ghosted u(flow);
  const double nu_t = 0.02;
  PetscVecHandle eddy;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), eddy.out()));
  PETSC_CHECK(VecSet(eddy, nu_t));
  const LocalField nu(grid.dm(), eddy);
  double worst = 0;
  for (int c = 0; c < 2; ++c)
    for_owned(grid, [&](const std::array<int, 3>& i) {
      double volume = 1;
      for (int d = 0; d < 3; ++d) volume *= grid.control_width(c, d, i[d]);
      const double d_c = subgrid_stress_divergence_at(grid, c, i, u.view, nu) / volume;
      const Vec3 x = grid.position(c, i[0], i[1], i[2]);
      worst = std::max(worst, std::abs(d_c - nu_t * -3 * taylor_green(x)(c)));  // laplacian = -3 u
    });
  return worst / (3 * nu_t);
}

TEST(SubgridStress, ConstantEddyViscosityGivesItsLaplacianToSecondOrder) {
  const double coarse = stress_divergence_error(16), fine = stress_divergence_error(32);
  const double order = std::log2(coarse / fine);
  std::printf("sub-grid stress divergence: error %.3e (16), %.3e (32), order %.2f\n", coarse, fine,
              order);
  EXPECT_LT(fine, 1e-2);
  EXPECT_GT(order, 1.9);
  EXPECT_LT(order, 2.2);
}

// The tabulated stresses (each edge's computed once for its four unknowns) against the per-point
// form, next to walls on a stretched grid with a varying eddy viscosity that vanishes beyond the
// walls, as the predictor has it: equal to rounding.
TEST(SubgridStress, TabulatedStressesGiveThePerPointDivergence) {
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid grid(
      MPI_COMM_WORLD,
      {Axis::uniform(0, 1, 6, true), Axis::stretched(0, 1, 0.3, 0.7, 0.05, 1.2),
       Axis::uniform(0, 0.5, 5, true)},
      b);
  NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  flow.set_velocity([](const Vec3& x) {
    return Vec3(std::sin(6 * x.x()) * x.y() * (1 - x.y()) + x.y(), std::cos(5 * x.z()) * x.y(),
                std::sin(3 * x.x() + 2 * x.y()));
  });
  const Ghosted u(flow);
  PetscVecHandle eddy;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), eddy.out()));
  {
    OwnedField e(grid.dm(), eddy);
    for_owned(grid, [&](const std::array<int, 3>& n) {
      const Vec3 x = grid.position(pressure, n[0], n[1], n[2]);
      e(n[0], n[1], n[2]) = 0.01 * (1 + x.y() * std::cos(4 * x.x()) + x.z());
    });
  }
  LocalField nu(grid.dm(), eddy);
  const IndexRange& g = grid.ghosted();
  for (int k = g.begin[2]; k < g.end[2]; ++k)
    for (int j = g.begin[1]; j < g.end[1]; ++j)
      for (int i = g.begin[0]; i < g.end[0]; ++i)
        if (j < 0 || j >= grid.cells(1)) nu(i, j, k) = 0;
  SubgridStress table;
  table.tabulate(grid, u.view, nu);
  double worst = 0, scale = 0;
  for (int c = 0; c < 3; ++c)
    for_owned(grid, [&](const std::array<int, 3>& n) {
      if (grid.boundary_face(c, n[c])) return;
      const double point = subgrid_stress_divergence_at(grid, c, n, u.view, nu);
      worst = std::max(worst, std::abs(table.divergence_at(grid, c, n) - point));
      scale = std::max(scale, std::abs(point));
    });
  EXPECT_GT(scale, 0);
  EXPECT_LT(worst, 1e-13 * scale);
}

// The model only dissipates: dE/dt gains -integral 2 nu_SGS S:S <= 0. A Taylor-Green vortex
// loses more energy with it than without, by about that integral.
TEST(Smagorinsky, TaylorGreenLosesMoreEnergyWithTheModel) {
  const StaggeredGrid grid(MPI_COMM_WORLD,
                           {Axis::uniform(0, 2 * pi, 16, true), Axis::uniform(0, 2 * pi, 16, true),
                            Axis::uniform(0, 2 * pi, 16, true)},
                           Boundaries::all_periodic());
  auto energy_after = [&](const std::string& model) {
    FlowSettings settings{.viscosity = 1e-3, .time_step = 0.02};
    settings.subgrid.model = model;
    settings.subgrid.smagorinsky_constant = 0.17;
    NavierStokes flow(grid, settings);
    flow.set_velocity([](const Vec3& x) {
      return Vec3(std::sin(x.x()) * std::cos(x.y()) * std::cos(x.z()),
                  -std::cos(x.x()) * std::sin(x.y()) * std::cos(x.z()), 0);
    });
    const double start = flow.kinetic_energy();
    for (int s = 0; s < 20; ++s) flow.step();
    return flow.kinetic_energy() / start;
  };
  const double dns = energy_after("none"), les = energy_after("smagorinsky");
  std::printf("Taylor-Green, 20 steps: energy kept %.6f (no model), %.6f (Smagorinsky)\n", dns,
              les);
  // 2 nu_SGS S:S, with (C Delta)^2 = (0.17 x 0.39)^2 = 4.5e-3 and |S| of order one, is several
  // times the resolved viscous loss 2 nu S:S at nu = 1e-3 (measured: 5.9 times).
  EXPECT_LT(les, dns);
  EXPECT_GT((1 - les) / (1 - dns), 2.0);
}

TEST(Smagorinsky, UnknownModelIsRefused) {
  SubgridSettings s;
  s.model = "wale";
  EXPECT_THROW(make_subgrid_model(s), InputError);
  s.model = "none";
  EXPECT_EQ(make_subgrid_model(s), nullptr);
}

}  // namespace
}  // namespace shapeflow::flow

// The direct solvers (pressure, and the Crank-Nicolson velocity solves) against the Krylov ones
// on the same flows: a channel (periodic x and z, walls in y, stretched towards the walls: FFTs
// along x and z), a duct (periodic x, walls in y and z, z stretched: an FFT and an eigenvector
// basis) and the sphere's box of the DNS (inflow, convective outflow and slip sides, stretched in
// every direction: two eigenvector bases). The same flow to the Krylov solvers' tolerance, and
// the direct solves' residuals at rounding. The walls' one-sided closure makes the velocity's
// operator along them unsymmetric: the duct's dense basis across its walls covers it. Built into
// the serial and the 2-rank flow tests.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>

#include "flow/direct_solver.hpp"
#include "flow/navier_stokes.hpp"
#include "tests/flow/flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

struct Run {
  std::array<std::vector<double>, 3> velocity;  // gathered on every rank
  double residual = 0, velocity_residual = 0;
  int velocity_iterations = 0;
};

StaggeredGrid channel_grid() {
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = BoundaryCondition::wall();
  b.side[1][1] = BoundaryCondition::wall();
  return StaggeredGrid(PETSC_COMM_WORLD,
                       {Axis::uniform(0, 2 * pi, 16, true),
                        Axis::stretched(0, 2, 0.5, 1.5, 0.1, 1.15), Axis::uniform(0, pi, 8, true)},
                       b);
}

StaggeredGrid duct_grid() {
  Boundaries b = Boundaries::all_periodic();
  for (int d : {1, 2})
    for (int s : {0, 1}) b.side[d][s] = BoundaryCondition::wall();
  return StaggeredGrid(PETSC_COMM_WORLD,
                       {Axis::uniform(0, 2 * pi, 16, true),
                        Axis::stretched(0, 2, 0.6, 1.4, 0.1, 1.2), Axis::uniform(0, 2, 24)},
                       b);
}

// The DNS box of `shapeflow ibm` in miniature: a uniform block stretched outwards at up to 1.3.
StaggeredGrid sphere_box_grid() {
  Boundaries b;
  b.side[0][0] = BoundaryCondition::inflow(Vec3(1, 0, 0));
  b.side[0][1] = BoundaryCondition::outflow(Vec3(1, 0, 0));
  for (int d : {1, 2})
    for (int s : {0, 1}) b.side[d][s] = BoundaryCondition::slip();
  return StaggeredGrid(
      PETSC_COMM_WORLD,
      {Axis::stretched(-4, 8, -1, 3, 0.25, 1.1), Axis::stretched(-4, 4, -1, 1, 0.25, 1.3),
       Axis::stretched(-3, 3, -1, 1, 0.2, 1.25)},
      b);
}

// rtol: CG's relative tolerance (near 1e-11 BoomerAMG's Chebyshev smoothing on the stretched
// DNS box can turn the preconditioner indefinite; 1e-10 is safe there). The viscosity makes the
// viscous number 0.6 to 2.5 on these grids: the velocity solves are far from the identity.
Run run(const StaggeredGrid& grid, const char* solver, const char* rtol = "1e-11",
        const char* velocity_solver = "krylov") {
  PetscOptionsSetValue(nullptr, "-poisson_solver", solver);
  PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", rtol);
  PetscOptionsSetValue(nullptr, "-velocity_solver", velocity_solver);
  PetscOptionsSetValue(nullptr, "-velocity_ksp_rtol", "1e-13");
  NavierStokes flow(grid, {.viscosity = 0.5, .time_step = 0.02, .body_force = Vec3(1, 0, 0)});
  flow.set_velocity([](const Vec3& x) {
    return Vec3(1 + 0.2 * std::sin(x.z()) * std::cos(2 * x.x()),
                0.1 * std::sin(x.x()) * std::sin(x.y()), 0.1 * std::cos(x.x() + x.z()));
  });
  for (int s = 0; s < 5; ++s) flow.step();
  Run r;
  r.residual = flow.poisson_report().residual;
  for (const SolveReport& report : flow.velocity_reports()) {
    r.velocity_residual = std::max(r.velocity_residual, report.residual);
    r.velocity_iterations += report.iterations;
  }
  for (int c = 0; c < 3; ++c) {
    Vec all;
    VecScatter to_all;
    VecScatterCreateToAll(flow.velocity(c), &to_all, &all);
    VecScatterBegin(to_all, flow.velocity(c), all, INSERT_VALUES, SCATTER_FORWARD);
    VecScatterEnd(to_all, flow.velocity(c), all, INSERT_VALUES, SCATTER_FORWARD);
    const PetscScalar* values;
    PetscInt n;
    VecGetSize(all, &n);
    VecGetArrayRead(all, &values);
    r.velocity[c].assign(values, values + n);
    VecRestoreArrayRead(all, &values);
    VecScatterDestroy(&to_all);
    VecDestroy(&all);
  }
  PetscOptionsClearValue(nullptr, "-poisson_solver");
  PetscOptionsClearValue(nullptr, "-poisson_ksp_rtol");
  PetscOptionsClearValue(nullptr, "-velocity_solver");
  PetscOptionsClearValue(nullptr, "-velocity_ksp_rtol");
  return r;
}

// CG at a relative tolerance of 1e-11 (1e-10) and the direct solve agree to 1e-9 of the velocity
// after five steps (the velocity is O(1)); the direct solve's residual is at rounding.
void expect_agreement(const StaggeredGrid& grid, const char* name, const char* rtol = "1e-11") {
  const Run direct = run(grid, "direct"), krylov = run(grid, "krylov", rtol);
  const double largest = test::largest_difference(direct.velocity, krylov.velocity);
  std::printf("%s: direct against CG: largest velocity difference %.2e; direct residual %.2e\n",
              name, largest, direct.residual);
  EXPECT_LT(largest, 1e-9);
  EXPECT_LT(direct.residual, 1e-11);
  // The velocity solves direct too (GMRES at 1e-13 against them): the same bound.
  const Run both = run(grid, "direct", "1e-11", "direct");
  const double velocity_largest = test::largest_difference(both.velocity, direct.velocity);
  std::printf(
      "%s: direct velocity solves against GMRES: largest velocity difference %.2e; "
      "residual %.2e (GMRES: %d iterations over the last step's components)\n",
      name, velocity_largest, both.velocity_residual, direct.velocity_iterations);
  EXPECT_GT(direct.velocity_iterations, 3);  // the solves were not trivial
  EXPECT_EQ(both.velocity_iterations, 0);
  EXPECT_LT(velocity_largest, 1e-9);
  EXPECT_LT(both.velocity_residual, 1e-11);
}

TEST(DirectSolver, AgreesWithTheKrylovSolverOnAStretchedChannel) {
  const StaggeredGrid grid = channel_grid();
  EXPECT_EQ(DirectSolver::line_direction(grid, pressure), 1);
  expect_agreement(grid, "channel (FFT, FFT)");
}

TEST(DirectSolver, AgreesWithTheKrylovSolverInAStretchedDuct) {
  const StaggeredGrid grid = duct_grid();
  EXPECT_LT(grid.cells(1), grid.cells(2));
  EXPECT_EQ(DirectSolver::line_direction(grid, pressure),
            2);  // the longer: a dense transform along y
  expect_agreement(grid, "duct (FFT, eigenvectors)");
}

TEST(DirectSolver, AgreesWithTheKrylovSolverInTheStretchedBoxOfTheDns) {
  const StaggeredGrid grid = sphere_box_grid();
  EXPECT_EQ(DirectSolver::line_direction(grid, pressure), 0);  // the most cells
  expect_agreement(grid, "DNS box (eigenvectors, eigenvectors)", "1e-10");
  // "auto" takes the direct solver here: the same flow as asking for it.
  EXPECT_EQ(test::largest_difference(run(grid, "auto").velocity, run(grid, "direct").velocity),
            0.0);
}

TEST(DirectSolver, AppliesWhereADirectionIsNotPeriodic) {
  const StaggeredGrid box = test::periodic_box(PETSC_COMM_WORLD, 8);  // three periodic
  EXPECT_EQ(DirectSolver::line_direction(box, pressure), -1);
  const StaggeredGrid channel = test::channel(PETSC_COMM_WORLD, 8, 1.0);
  EXPECT_EQ(DirectSolver::line_direction(channel, pressure), 1);
  // Past the limit on the dense transforms' sizes the automatic choice keeps multigrid.
  const StaggeredGrid dns = sphere_box_grid();
  const int dense = dns.cells(1) + dns.cells(2);
  EXPECT_EQ(DirectSolver::line_direction(dns, pressure, dense), 0);
  EXPECT_EQ(DirectSolver::line_direction(dns, pressure, dense - 1), -1);
  // A velocity component across a side takes its lines along itself (its boundary faces are
  // rows of the lines); one along a periodic direction, the pressure's choice.
  EXPECT_EQ(DirectSolver::line_direction(dns, 1), 1);
  EXPECT_EQ(DirectSolver::line_direction(channel, 0), 1);
  EXPECT_EQ(DirectSolver::line_direction(channel, 1), 1);
}

}  // namespace
}  // namespace shapeflow::flow

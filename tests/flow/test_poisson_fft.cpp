// The FFT pressure solver against the Krylov one on the same channel (periodic x and z, walls in
// y, stretched towards the walls): the same flow to the Krylov solver's tolerance, and its own
// residual at rounding. Built into the serial and the 2-rank flow tests.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>

#include "flow/navier_stokes.hpp"
#include "flow/poisson_fft.hpp"
#include "tests/flow/flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

struct ChannelRun {
  std::array<std::vector<double>, 3> velocity;  // gathered on every rank
  double residual = 0, rhs_scale = 0;
};

ChannelRun channel_run(const char* solver) {
  PetscOptionsSetValue(nullptr, "-poisson_solver", solver);
  PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-11");
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = BoundaryCondition::wall();
  b.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid grid(
      PETSC_COMM_WORLD,
      {Axis::uniform(0, 2 * pi, 16, true), Axis::stretched(0, 2, 0.5, 1.5, 0.1, 1.15),
       Axis::uniform(0, pi, 8, true)},
      b);
  EXPECT_EQ(FftPoisson::line_direction(grid), 1);
  NavierStokes flow(grid, {.viscosity = 0.01, .time_step = 0.02, .body_force = Vec3(1, 0, 0)});
  flow.set_velocity([](const Vec3& x) {
    return Vec3(x.y() * (2 - x.y()) + 0.2 * std::sin(x.z()) * std::cos(2 * x.x()),
                0.1 * std::sin(x.x()) * std::sin(pi * x.y() / 2), 0.1 * std::cos(x.x() + x.z()));
  });
  for (int s = 0; s < 5; ++s) flow.step();
  ChannelRun r;
  r.residual = flow.poisson_report().residual;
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
  return r;
}

// CG at a relative tolerance of 1e-11 and the direct solve agree to 1e-9 of the velocity after
// five steps (the velocity is O(1)); the direct solve's residual is at rounding.
TEST(FftPoisson, AgreesWithTheKrylovSolverOnAStretchedChannel) {
  const ChannelRun fft = channel_run("fft"), krylov = channel_run("krylov");
  double largest = 0;
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < fft.velocity[c].size(); ++i)
      largest = std::max(largest, std::abs(fft.velocity[c][i] - krylov.velocity[c][i]));
  std::printf("FFT against CG: largest velocity difference %.2e; FFT residual %.2e\n", largest,
              fft.residual);
  EXPECT_LT(largest, 1e-9);
  EXPECT_LT(fft.residual, 1e-11);
}

TEST(FftPoisson, AppliesOnlyWithTwoPeriodicUniformDirections) {
  const StaggeredGrid box = test::periodic_box(PETSC_COMM_WORLD, 8);  // three periodic
  EXPECT_EQ(FftPoisson::line_direction(box), -1);
  const StaggeredGrid channel = test::channel(PETSC_COMM_WORLD, 8, 1.0);
  EXPECT_EQ(FftPoisson::line_direction(channel), 1);
}

}  // namespace
}  // namespace shapeflow::flow

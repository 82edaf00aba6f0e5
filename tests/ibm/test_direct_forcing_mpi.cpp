// The forced flow past a sphere gives the same loads and slip on 1 and on 2 ranks (markers whose
// kernels straddle the ranks are forced by both for their parts), to the solver tolerance.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cstdio>

#include "core/runtime/runtime.hpp"
#include "core/shapes/primitives.hpp"
#include "ibm/direct_forcing.hpp"
#include "periodic_cube.hpp"

namespace shapeflow::ibm {
namespace {

struct Loads {
  Vec3 force, torque;
  double slip;
};

Loads run(MPI_Comm comm) {
  const double h = 1.0 / 8;
  const flow::StaggeredGrid grid = test::periodic_cube(comm, 3.0, h);
  ImmersedBody body = ImmersedBody::of(std::make_shared<Sphere>(0.5), h, 0.3 * h);
  body.centre = Vec3(0.05, -0.02, 0.03);  // off the grid's symmetry, so that torques arise
  DirectForcing solver(grid, {.viscosity = 0.05, .time_step = 0.05}, body, "roma3", {});
  solver.set_velocity([](const Vec3&) { return Vec3(1, 0.2, 0); });
  for (int s = 0; s < 8; ++s) solver.step();
  return {solver.loads().force, solver.loads().torque, solver.slip()};
}

TEST(DirectForcingMpi, SameLoadsOnOneAndTwoRanks) {
  ASSERT_EQ(Runtime::size(), 2);
  PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-11");
  PetscOptionsSetValue(nullptr, "-velocity_ksp_rtol", "1e-11");
  const Loads parallel = run(PETSC_COMM_WORLD);
  const Loads serial = run(PETSC_COMM_SELF);
  const double df = (parallel.force - serial.force).norm() / serial.force.norm();
  const double dt = (parallel.torque - serial.torque).norm() / serial.torque.norm();
  if (Runtime::rank() == 0)
    std::printf("force (%.6f, %.6f, %.6f), torque (%.3e, %.3e, %.3e); 1 vs 2 ranks: %.1e, %.1e\n",
                serial.force.x(), serial.force.y(), serial.force.z(), serial.torque.x(),
                serial.torque.y(), serial.torque.z(), df, dt);
  EXPECT_LT(df, 1e-8);
  EXPECT_LT(dt, 1e-6);
  EXPECT_NEAR(parallel.slip, serial.slip, 1e-9);
}

}  // namespace
}  // namespace shapeflow::ibm

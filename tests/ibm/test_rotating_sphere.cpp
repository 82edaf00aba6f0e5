// A sphere rotating at Omega in fluid at rest, Re_R = Omega d^2 / nu = 0.1: the torque tends to
// Stokes's 8 pi mu a^3 Omega (Lamb 1932, art. 334), within 2% at d/h = 16 (issue 4). A periodic
// box of 4 d: the images' rotlets change the torque by about the solid fraction, 0.8%.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "core/shapes/primitives.hpp"
#include "ibm/direct_forcing.hpp"
#include "periodic_cube.hpp"

namespace shapeflow::ibm {
namespace {

TEST(RotatingSphere, TorqueMatchesStokes) {
  const double d = 1, a = d / 2, h = d / 16, nu = 1, omega = 0.1, box = 4;
  const flow::StaggeredGrid grid = test::periodic_cube(PETSC_COMM_WORLD, box, h);
  ImmersedBody body = ImmersedBody::of(std::make_shared<Sphere>(a), h, 0.3 * h);
  body.angular_velocity = Vec3(0, 0, omega);
  DirectForcing solver(grid, {.viscosity = nu, .time_step = 8 * h * h / nu}, body, "roma3", {});
  // The rotating flow reaches its steady state in a few viscous times a^2 / nu.
  for (int s = 0; s < 200; ++s) solver.step();
  const double stokes = 8 * pi * nu * a * a * a * omega;
  const double torque = -solver.loads().torque.z();  // the fluid resists the rotation
  std::printf("d/h = 16: torque %.5e, Stokes 8 pi mu a^3 Omega %.5e, error %.2f%%\n", torque,
              stokes, 100 * (torque / stokes - 1));
  EXPECT_NEAR(torque / stokes, 1.0, 0.02);
}

}  // namespace
}  // namespace shapeflow::ibm

// The DEM time loop: external loads (the coupling's fluid force and torque) enter Newton's and
// Euler's laws, and carry over a reordering of the particles.
#include <gtest/gtest.h>

#include "tests/dem/dem_fixtures.hpp"

namespace shapeflow::dem {
namespace {

// A constant force F and torque T on a free sphere: v = F t / m and w = T t / I exactly, since
// the explicit update of a constant acceleration makes no truncation error (paper eqs 1, 5).
TEST(DemSystem, ExternalLoadsAccelerateAndSpinAFreeSphere) {
  auto system = test::sphere_system(test::glass(0.5), "walton_braun", 1e-6, false);
  system->particles.add(0, 0, Vec3::Zero(), Vec3::Zero());
  system->particles.add(1, 0, Vec3(0.05, 0, 0), Vec3::Zero());  // a second, unloaded sphere
  EXPECT_FALSE(system->particles.has_external_loads());
  system->particles.enable_external_loads();
  const Vec3 force(2e-5, -1e-5, 3e-5), torque(1e-9, 0, -2e-9);
  system->particles.external_force[0] = force;
  system->particles.external_torque[0] = torque;
  system->initialise();
  const long steps = 1000;
  for (long n = 0; n < steps; ++n) system->step();
  const double t = steps * 1e-6;
  using test::density, test::radius;
  const double mass = density * 4.0 / 3.0 * pi * radius * radius * radius;
  const double inertia = 0.4 * mass * radius * radius;
  const auto& p = system->particles;
  const std::size_t loaded = p.id[0] == 0 ? 0 : 1;  // wherever a sort has put it
  EXPECT_NEAR((p.velocity[loaded] - force * t / mass).norm(), 0.0, 1e-12 * force.norm() * t / mass);
  EXPECT_NEAR((p.omega_body[loaded] - torque * t / inertia).norm(), 0.0,
              1e-12 * torque.norm() * t / inertia);
  EXPECT_EQ(p.velocity[1 - loaded].norm(), 0.0);
  EXPECT_FALSE(system->conserves_energy()) << "work is done on the particles";
}

}  // namespace
}  // namespace shapeflow::dem

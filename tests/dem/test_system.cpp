// The DEM time loop: external loads (the coupling's fluid force and torque) enter Newton's and
// Euler's laws, and carry over a reordering of the particles; the walls' impulses are the
// momentum they give the particles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

// One glass sphere of the contact-law tests over the floor z = 0, under gravity g.
std::unique_ptr<DemSystem> sphere_on_floor(const Vec3& g, double friction, double dt) {
  DemSettings settings;
  settings.gravity = g;
  return test::sphere_system(test::glass(0.5, friction), "hertz_damped", dt, true, settings);
}

const double sphere_mass = test::density * 4.0 / 3.0 * pi * std::pow(test::radius, 3);

// A sphere dropped with a sideways velocity and spin bounces along a rough floor: whatever the
// contacts did, the floor's impulse and gravity's m g t add up to the change of its momentum, to
// rounding (Newton's second law summed over the steps of the explicit update, paper eq 1).
TEST(DemSystem, TheWallsImpulsesAreTheMomentumTheyGiveTheParticles) {
  const double dt = 1e-7;
  const long steps = 100000;
  const Vec3 g(0, 0, -9.81);
  auto system = sphere_on_floor(g, 0.4, dt);
  system->particles.add(0, 0, Vec3(0, 0, 1.2 * test::radius), Vec3(0.3, -0.1, -0.5),
                        Quat::Identity(), Vec3(200, 0, 50));
  system->initialise();
  const Vec3 start = system->particles.velocity[0];
  for (long n = 0; n < steps; ++n) system->step();
  const std::vector<Vec3> impulses = system->take_wall_impulses();
  ASSERT_EQ(impulses.size(), 1u);
  const Vec3 change = sphere_mass * (system->particles.velocity[0] - start);
  EXPECT_GT(impulses[0].z(), sphere_mass * 0.5) << "the floor stopped the fall";
  EXPECT_GT(std::abs(impulses[0].x()), 0.0) << "and its friction acted";
  // Rounding over 1e5 steps: 1e-9 of the momentum m |v0|; a single step's impulse lost, m g dt,
  // would be 2e-6 of it.
  EXPECT_NEAR((impulses[0] - (change - sphere_mass * g * (steps * dt))).norm(), 0.0,
              1e-9 * sphere_mass * start.norm());
}

// A hard floor (dem/hard_wall.hpp) reverses a sphere's approach of 1 m/s at e = 0.8 at once: its
// impulse is m (1 + e) v, exactly as the rebound's velocity change.
TEST(DemSystem, AHardWallsImpulseIsItsRebound) {
  DemSettings settings;
  settings.hard_walls = true;
  auto system = test::sphere_system(test::glass(0.8), "hertz_damped", 1e-5, true, settings);
  system->particles.add(0, 0, Vec3(0, 0, 1.5 * test::radius), Vec3(0, 0, -1));
  system->initialise();
  for (int n = 0; n < 200; ++n) system->step();  // 2 ms: one rebound, then away
  EXPECT_NEAR(system->particles.velocity[0].z(), 0.8, 1e-12);
  const Vec3 impulse = system->take_wall_impulses()[0];
  EXPECT_NEAR(impulse.z(), sphere_mass * 1.8, 1e-12 * sphere_mass);
  EXPECT_NEAR(impulse.x(), 0.0, 1e-15 * sphere_mass);
}

// A sphere on a slope of 30 degrees (gravity tilted over a level floor) rolls without slipping
// when the friction exceeds 2/7 tan(theta) = 0.165: the floor carries m g cos(theta) and its
// friction brakes the sphere by 2/7 m g sin(theta), so that it accelerates at 5/7 g sin(theta)
// (Kleppner & Kolenkow, An Introduction to Mechanics, 2nd ed., ch. 7). The mean forces over 20
// ms, once the drop's bounces have died down, to 0.5% (the contact spring's ringing).
TEST(DemSystem, AFloorCarriesAndBrakesASphereRollingDownIt) {
  const double dt = 1e-7, theta = pi / 6, g = 9.81;
  auto system = sphere_on_floor(g * Vec3(std::sin(theta), 0, -std::cos(theta)), 0.5, dt);
  system->particles.add(0, 0, Vec3(-0.05, 0, test::radius), Vec3::Zero());
  system->initialise();
  for (long n = 0; n < 50000; ++n) system->step();  // 5 ms: the landing
  system->take_wall_impulses();
  const long steps = 200000;
  for (long n = 0; n < steps; ++n) system->step();
  const Vec3 mean_force = system->take_wall_impulses()[0] / (steps * dt);
  EXPECT_EQ(system->take_wall_impulses()[0], Vec3::Zero()) << "a new interval starts at zero";
  const double normal = sphere_mass * g * std::cos(theta),
               braking = 2.0 / 7.0 * sphere_mass * g * std::sin(theta);
  std::printf(
      "floor's mean force: normal %.6g (m g cos %.6g), along the slope %.6g (-2/7 m g "
      "sin %.6g)\n",
      mean_force.z(), normal, mean_force.x(), -braking);
  EXPECT_NEAR(mean_force.z(), normal, 0.005 * normal);
  EXPECT_NEAR(mean_force.x(), -braking, 0.005 * braking);
  EXPECT_NEAR(mean_force.y(), 0.0, 1e-9 * normal);
}

}  // namespace
}  // namespace shapeflow::dem

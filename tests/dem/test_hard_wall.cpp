// dem/hard_wall: the frictionless rebound of rigid bodies from a wall. A sphere keeps its
// tangential velocity and spin and reverses its normal velocity times e; a tilted spheroid clump
// (which turns as it rebounds) conserves its kinetic energy at e = 1 and its angular momentum
// about the contact point (the impulse acts there, along the normal), the textbook rigid-body
// collision (e.g. Brach 1991, Mechanical Impact Dynamics); a sphere between two hard walls in a
// DemSystem bounces with no loss for thousands of steps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/shapes/primitives.hpp"
#include "dem/hard_wall.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem {
namespace {

const Wall floor_wall{"floor", Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), 0};

TEST(HardWall, SphereReversesItsNormalVelocityTimesRestitution) {
  const ParticleType t = make_particle_type("s", Sphere(1e-3), 1, 2500, 0);
  Vec3 x(0, 0, 0.9e-3), v(0.3, -0.1, -2.0), omega(5, 1, 0);
  Quat q = Quat::Identity();
  ASSERT_TRUE(rebound_from(floor_wall, t, 0.8, {x, v, q, omega}));
  EXPECT_NEAR(x.z(), 1e-3, 1e-15);  // moved out of the wall
  EXPECT_NEAR(v.z(), 1.6, 1e-12);   // -e v_n
  EXPECT_EQ(v.x(), 0.3);            // frictionless: the tangential velocity and spin stay
  EXPECT_EQ(v.y(), -0.1);
  EXPECT_EQ(omega, Vec3(5, 1, 0));
  // Leaving the wall already, or clear of it: no impulse.
  Vec3 x2(0, 0, 0.9e-3), v2(0, 0, 0.5), w2 = Vec3::Zero();
  rebound_from(floor_wall, t, 0.8, {x2, v2, q, w2});
  EXPECT_EQ(v2.z(), 0.5);
  Vec3 x3(0, 0, 2e-3), v3(0, 0, -1);
  EXPECT_FALSE(rebound_from(floor_wall, t, 0.8, {x3, v3, q, w2}));
}

TEST(HardWall, TiltedClumpConservesEnergyAndAngularMomentumAboutTheContact) {
  const ParticleType t = make_particle_type("rod", Spheroid::from_d_eq(2e-3, 3.0), 8, 1000, 0);
  // Axis 30 degrees from the wall, the lower end just into it, falling and spinning.
  const Quat q0(Eigen::AngleAxisd(pi / 3, Vec3::UnitY()));
  Quat q = q0;
  double lowest = 1e9;
  for (const auto& s : t.spheres) lowest = std::min(lowest, (q * s.centre).z() - s.radius);
  Vec3 x(0, 0, -lowest - 1e-6), v(0.2, 0.05, -1.0), omega_body(3, -7, 2);
  auto energy = [&](const Vec3& vel, const Vec3& w) {
    return 0.5 * t.mass * vel.squaredNorm() + 0.5 * w.cwiseProduct(w).dot(t.inertia);
  };
  // The contact point: the deepest sub-sphere's lowest point, before the push-out.
  Vec3 contact = Vec3::Zero();
  double deepest = 0;
  for (const auto& s : t.spheres) {
    const Vec3 c = x + q * s.centre;
    if (s.radius - c.z() > deepest) {
      deepest = s.radius - c.z();
      contact = c - s.radius * Vec3::UnitZ();
    }
  }
  auto angular_momentum = [&](const Vec3& centre, const Vec3& vel, const Vec3& w) {
    const Vec3 spin = q * Vec3(w.cwiseProduct(t.inertia));
    return Vec3(spin + t.mass * (centre - contact).cross(vel));
  };
  // Newton's law of restitution holds at the contact point, not at the centre (a spinning rod
  // may keep falling while its end bounces).
  const Vec3 arm = contact - x;
  auto contact_speed = [&](const Vec3& vel, const Vec3& w) {
    return (vel + Vec3(q * w).cross(arm)).z();
  };
  const double approach = contact_speed(v, omega_body);
  const double before = energy(v, omega_body);
  const Vec3 momentum_before = angular_momentum(x, v, omega_body);
  const Vec3 x_before = x;
  ASSERT_TRUE(rebound_from(floor_wall, t, 1.0, {x, v, q, omega_body}));
  const double after = energy(v, omega_body);
  std::printf("energy %.6e -> %.6e J (%.1e); the centre's normal velocity -1 -> %.4f m/s\n", before,
              after, after / before - 1, v.z());
  EXPECT_NEAR(after, before, 1e-12 * before);
  // About the contact point, with the centre where it was hit (the push-out is a shift of the
  // position, not of the motion): the impulse has no moment there.
  EXPECT_LT((angular_momentum(x_before, v, omega_body) - momentum_before).norm(),
            1e-12 * momentum_before.norm());
  EXPECT_NEAR(contact_speed(v, omega_body), -approach, 1e-12);  // e = 1 at the contact
  EXPECT_NE(omega_body, Vec3(3, -7, 2));                        // and turned
  EXPECT_NEAR(v.x(), 0.2, 1e-15);                               // no friction
}

TEST(HardWall, SphereBouncesBetweenTwoWallsWithoutLoss) {
  std::vector<ParticleType> types{make_particle_type("s", Sphere(1e-3), 1, 2500, 0)};
  const Material m{
      .youngs_modulus = 1e7, .poisson_ratio = 0.3, .restitution = 1.0, .friction = 0.5};
  Domain domain{Vec3(-0.01, 0, -0.01), Vec3(0.01, 0.01, 0.01), {true, false, true}};
  std::vector<Wall> walls{{"low", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero(), 0},
                          {"high", Vec3(0, 0.01, 0), -Vec3::UnitY(), Vec3::Zero(), 0}};
  DemSettings settings;
  settings.time_step = 1e-4;  // 0.1 mm per step at 1 m/s: no soft contact would be resolved
  settings.hard_walls = true;
  DemSystem system(types, {m}, walls, domain, make_normal_model("hertz_damped"),
                   make_rotation_integrator("seelen_2016"), settings);
  system.particles.add(0, 0, Vec3(0, 0.005, 0), Vec3(0.3, 1.0, 0));
  system.initialise();
  int bounces = 0;
  double previous = 1.0;
  for (int n = 0; n < 5000; ++n) {
    system.step();
    const double vy = system.particles.velocity[0].y();
    bounces += (vy > 0) != (previous > 0);
    previous = vy;
    const double y = system.particles.position[0].y();
    ASSERT_GE(y, 1e-3 - 1e-15);
    ASSERT_LE(y, 0.009 + 1e-15);
  }
  EXPECT_GE(bounces, 60);  // 0.5 s at 1 m/s across 8 mm
  EXPECT_DOUBLE_EQ(std::abs(system.particles.velocity[0].y()), 1.0);
  EXPECT_DOUBLE_EQ(system.particles.velocity[0].x(), 0.3);
}

}  // namespace
}  // namespace shapeflow::dem

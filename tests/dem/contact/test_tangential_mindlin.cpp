// Oblique impacts of a sphere on a wall: the tangential spring with Coulomb's cap.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/dem/dem_fixtures.hpp"

namespace shapeflow::dem {
namespace {

using test::radius;

struct Rebound {
  Vec3 velocity, omega;
};

Rebound impact(const Material& m, const Vec3& velocity, const Vec3& omega = Vec3::Zero()) {
  auto system = test::sphere_system(m, "walton_braun", 2e-8);
  system->particles.add(0, 0, Vec3(0, 0, radius + 1e-8), velocity, Quat::Identity(), omega);
  system->initialise();
  test::run_through_contact(*system);
  return {system->particles.velocity[0], system->omega_world(0)};
}

// Rigid-body impulse theory (e.g. Maw, Barber & Fawcett 1976; Brach 1991): when the contact slides
// throughout, J_t = mu J_n with J_n = m (1 + e) v_n, so v_t' = v_t - mu (1 + e) v_n and
// w' = 5 mu (1 + e) v_n / (2 R) for a solid sphere. It slides throughout when
// v_t > 7/2 mu (1 + e) v_n.
TEST(TangentialMindlin, GrossSlidingMatchesImpulseTheory) {
  for (double e : {0.5, 0.9})
    for (double mu : {0.1, 0.3}) {
      const double vn = 0.5, vt = 4.0 * 3.5 * mu * (1 + e) * vn;
      const Rebound r = impact(test::glass(e, mu), Vec3(vt, 0, -vn));
      const double expected_vt = vt - mu * (1 + e) * vn;
      // Issue 3: rebound angular velocity and tangential restitution within 2%.
      EXPECT_NEAR(r.velocity.x() / vt, expected_vt / vt, 0.02 * expected_vt / vt)
          << "e = " << e << ", mu = " << mu;
      const double expected_omega = 5.0 * mu * (1 + e) * vn / (2 * radius);
      EXPECT_NEAR(r.omega.y(), expected_omega, 0.02 * expected_omega)
          << "e = " << e << ", mu = " << mu;
      EXPECT_NEAR(r.velocity.z(), e * vn, 0.01 * e * vn);
    }
}

double kinetic_energy(const Vec3& v, const Vec3& w) {
  const double mass = test::density * 4.0 / 3.0 * pi * std::pow(radius, 3);
  return 0.5 * mass * v.squaredNorm() + 0.5 * 0.4 * mass * radius * radius * w.squaredNorm();
}

// In the sticking regime the tangential spring stores and returns energy; a correct incremental
// spring never returns more than it stored, at any angle of incidence, even for elastic normal
// contact.
TEST(TangentialMindlin, NoEnergyGainAtAnyAngle) {
  for (double e : {1.0, 0.7})
    for (double angle = 5; angle < 90; angle += 10) {
      const double a = angle * pi / 180, speed = 0.5;
      const Vec3 v(speed * std::sin(a), 0, -speed * std::cos(a));
      const Rebound r = impact(test::glass(e, 0.5), v);
      const double before = kinetic_energy(v, Vec3::Zero());
      const double after = kinetic_energy(r.velocity, r.omega);
      EXPECT_LE(after, before * (1 + 1e-9)) << "angle " << angle << ", e = " << e;
    }
  // A spinning sphere dropped vertically: back-spin is turned into motion, not created.
  const Vec3 v(0, 0, -0.5), w(0, 300.0, 0);
  const Rebound r = impact(test::glass(1.0, 0.5), v, w);
  EXPECT_LE(kinetic_energy(r.velocity, r.omega), kinetic_energy(v, w) * (1 + 1e-9));
}

// Two frictional spheres in an oblique, spinning collision: the contact forces are equal and
// opposite and act at the contact point, so linear momentum and angular momentum about the
// origin (orbital plus spin) are conserved to rounding through the impact (Newton's third law and
// paper eq 9), and the pair gains no energy; with sliding and sticking both present.
TEST(TangentialMindlin, PairImpactConservesMomentaWithoutEnergyGain) {
  auto system = test::sphere_system(test::glass(0.7, 0.3), "walton_braun", 1e-8, false);
  const double r = test::radius;
  system->particles.add(0, 0, Vec3(0, 0, 0), Vec3(0.3, 0.1, 0), Quat::Identity());
  system->particles.add(1, 0, Vec3(2.001 * r, 0.6 * r, 0.2 * r), Vec3(-0.2, 0, 0.05),
                        Quat::Identity());
  system->particles.omega_body[0] = Vec3(0, 0, 40);
  system->particles.omega_body[1] = Vec3(10, -30, 0);
  system->initialise();
  const Energies before = system->energies();
  ASSERT_GT(test::run_through_contact(*system), 10);
  const Energies after = system->energies();
  const double p_scale = before.momentum.norm(), l_scale = before.angular_momentum.norm();
  std::printf(
      "pair impact: momentum change %.1e, angular momentum change %.1e (relative), kinetic "
      "energy after / before %.4f\n",
      (after.momentum - before.momentum).norm() / p_scale,
      (after.angular_momentum - before.angular_momentum).norm() / l_scale,
      (after.translational + after.rotational) / (before.translational + before.rotational));
  EXPECT_LT((after.momentum - before.momentum).norm(), 1e-12 * p_scale);
  EXPECT_LT((after.angular_momentum - before.angular_momentum).norm(), 1e-9 * l_scale);
  EXPECT_LT(after.translational + after.rotational, before.translational + before.rotational);
}

}  // namespace
}  // namespace shapeflow::dem

// dem/hard_collision: impulsive, frictionless collisions between particles detected a step ahead.
// The look-ahead solves |d + w t| = r_a + r_b exactly; two equal spheres exchange their normal
// velocities at e = 1 and keep e times their approach speed otherwise, even when they travel
// several diameters a step (soft contacts would let them pass through each other); two spinning
// spheroid clumps conserve kinetic energy at e = 1, and linear and angular momentum at any e,
// with Newton's restitution at the contact point (the textbook rigid-body impact, e.g. Brach 1991,
// Mechanical Impact Dynamics, ch. 4).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"
#include "dem/hard_collision.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem {
namespace {

const double inf = std::numeric_limits<double>::infinity();

TEST(HardCollision, TimeToContactIsTheEarlierRootOfTheSweptDistance) {
  // Head on: the gap of 2 closes at unit speed after t = 2.
  EXPECT_NEAR(time_to_contact(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1, 5), 2, 1e-15);
  EXPECT_EQ(time_to_contact(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1, 1.5), inf);  // not within the step
  // Grazing: |(3 - t, 0.6)| = 1 at 3 - t = 0.8.
  EXPECT_NEAR(time_to_contact(Vec3(3, 0.6, 0), Vec3(-1, 0, 0), 1, 5), 2.2, 1e-14);
  EXPECT_EQ(time_to_contact(Vec3(3, 1.2, 0), Vec3(-1, 0, 0), 1, 5), inf);  // misses
  EXPECT_EQ(time_to_contact(Vec3(3, 0, 0), Vec3(1, 0, 0), 1, 5), inf);     // moving apart
  // Touching already: 0 while approaching, none while separating.
  EXPECT_EQ(time_to_contact(Vec3(0.9, 0, 0), Vec3(-1, 0.5, 0), 1, 5), 0);
  EXPECT_EQ(time_to_contact(Vec3(0.9, 0, 0), Vec3(1, 0.5, 0), 1, 5), inf);
}

// Two spheres of radius 1 mm in a periodic box, no gravity, hard collisions of restitution e.
std::unique_ptr<DemSystem> two_spheres(double restitution, double time_step) {
  std::vector<ParticleType> types{make_particle_type("s", Sphere(1e-3), 1, 2500, 0)};
  const Material m{
      .youngs_modulus = 1e7, .poisson_ratio = 0.3, .restitution = restitution, .friction = 0.5};
  const Domain domain{Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05), {true, true, true}};
  DemSettings settings;
  settings.time_step = time_step;
  settings.gravity = Vec3::Zero();
  settings.hard_particle_collisions = true;
  settings.skin = 0.03;
  return std::make_unique<DemSystem>(types, std::vector<Material>{m}, std::vector<Wall>{}, domain,
                                     make_normal_model("hertz_damped"),
                                     make_rotation_integrator("seelen_2016"), settings);
}

TEST(HardCollision, EqualSpheresExchangeTheirNormalVelocitiesInOneLongStep) {
  // 1 m/s each at 1e-2 s a step: 5 diameters of relative travel a step, from 3 mm apart.
  auto s = two_spheres(1.0, 1e-2);
  s->particles.add(0, 0, Vec3(-1.5e-3, 0, 0), Vec3(1, 0.2, 0));
  s->particles.add(1, 0, Vec3(1.5e-3, 0.5e-3, 0), Vec3(-1, 0, 0.1));
  s->initialise();
  s->step();
  // Contact at t with |(3e-3 - 2t, 0.5e-3 - 0.2t)| = 2e-3; the impulse acts along that normal.
  const double t = time_to_contact(Vec3(-3e-3, -0.5e-3, 0), Vec3(2, 0.2, -0.1), 2e-3, 1e-2);
  const Vec3 n = (Vec3(-3e-3, -0.5e-3, 0) + t * Vec3(2, 0.2, -0.1)).normalized();  // 1 from 0
  const Vec3 v0(1, 0.2, 0), v1(-1, 0, 0.1);
  const Vec3 swap = (v1 - v0).dot(n) * n;  // equal masses, e = 1: the normal parts exchange
  EXPECT_LT((s->particles.velocity[0] - (v0 + swap)).norm(), 1e-14);
  EXPECT_LT((s->particles.velocity[1] - (v1 - swap)).norm(), 1e-14);
  // The event-driven path: the old velocity until t, the new one after.
  const Vec3 x0 = Vec3(-1.5e-3, 0, 0) + t * v0 + (1e-2 - t) * (v0 + swap);
  EXPECT_LT((s->particles.position[0] - x0).norm(), 1e-17);
  EXPECT_EQ(s->particles.omega_body[0], Vec3::Zero());  // frictionless: no spin
  EXPECT_DOUBLE_EQ(s->hard_collisions(), 1.0);
  // Moving apart now: no second collision.
  s->step();
  EXPECT_DOUBLE_EQ(s->hard_collisions(), 1.0);
}

TEST(HardCollision, RestitutionScalesTheApproachSpeedAndMomentumIsKept) {
  auto s = two_spheres(0.7, 1e-3);
  s->particles.add(0, 0, Vec3(-3e-3, 0, 0), Vec3(2, 0, 0));
  s->particles.add(1, 0, Vec3(3e-3, 0, 0), Vec3(-0.5, 0, 0));
  s->initialise();
  for (int n = 0; n < 10; ++n) s->step();
  const double v0 = s->particles.velocity[0].x(), v1 = s->particles.velocity[1].x();
  EXPECT_NEAR(v1 - v0, 0.7 * 2.5, 1e-14);  // separation speed e times the approach speed
  EXPECT_NEAR(v0 + v1, 1.5, 1e-14);        // equal masses: momentum
  EXPECT_DOUBLE_EQ(s->hard_collisions(), 1.0);
  // Soft contacts at this step would have let them pass: 2.5 mm of travel a step against a
  // contact of microseconds.
}

// Two spheroid clumps of aspect ratio 3, tilted and spinning, colliding off-centre; resolved by
// HardCollisions directly from their sub-spheres.
TEST(HardCollision, SpinningClumpsConserveEnergyAndMomentaAboutTheOrigin) {
  const ParticleType rod = make_particle_type("rod", Spheroid::from_d_eq(2e-3, 3.0), 8, 1000, 0);
  const std::vector<ParticleType> types{rod};
  for (double e : {1.0, 0.5}) {
    Particles p;
    p.add(0, 0, Vec3(-1.6e-3, 0.3e-3, 0.1e-3), Vec3(1.0, 0.1, 0),
          Quat(Eigen::AngleAxisd(0.7, Vec3(0.3, 1, 0.2).normalized())), Vec3(40, -25, 60));
    p.add(1, 0, Vec3(1.6e-3, -0.2e-3, 0), Vec3(-0.8, 0, 0.05),
          Quat(Eigen::AngleAxisd(-1.1, Vec3(1, 0.2, 0.5).normalized())), Vec3(-30, 10, 5));
    SubSpheres subs;
    std::vector<Vec3> omega_world;
    for (std::size_t i = 0; i < 2; ++i) {
      omega_world.push_back(p.orientation[i] * p.omega_body[i]);
      for (std::size_t k = 0; k < rod.spheres.size(); ++k) {
        const Vec3 arm = p.orientation[i] * rod.spheres[k].centre;
        subs.centre.push_back(p.position[i] + arm);
        subs.arm.push_back(arm);
        subs.radius.push_back(rod.spheres[k].radius);
        subs.owner.push_back(int(i));
        subs.key.push_back(std::int64_t(i) * 1024 + std::int64_t(k));
      }
    }
    std::vector<NeighbourPair> pairs;
    for (std::size_t a = 0; a < rod.spheres.size(); ++a)
      for (std::size_t b = rod.spheres.size(); b < subs.size(); ++b)
        pairs.push_back({int(a), int(b), 0, {}});
    auto energy = [&] {
      double sum = 0;
      for (std::size_t i = 0; i < 2; ++i)
        sum += 0.5 * rod.mass * p.velocity[i].squaredNorm() +
               0.5 * p.omega_body[i].cwiseProduct(p.omega_body[i]).dot(rod.inertia);
      return sum;
    };
    auto momentum = [&] { return Vec3(rod.mass * (p.velocity[0] + p.velocity[1])); };
    auto angular_momentum = [&] {
      Vec3 sum = Vec3::Zero();
      for (std::size_t i = 0; i < 2; ++i)
        sum += rod.mass * p.position[i].cross(p.velocity[i]) +
               p.orientation[i] * Vec3(rod.inertia.cwiseProduct(p.omega_body[i]));
      return sum;
    };
    const double e0 = energy();
    const Vec3 p0 = momentum(), l0 = angular_momentum();
    HardCollisions hard;
    const HardCollisions::Step step{
        subs, p, 2, omega_world.data(), types, [e](int, int) { return e; }, nullptr, 1e-3};
    ASSERT_EQ(hard.resolve(step, pairs), 1.0);
    const double e1 = energy();
    std::printf("e = %.1f: kinetic energy %.6e -> %.6e J (%.2e)\n", e, e0, e1, e1 / e0 - 1);
    if (e == 1.0)
      EXPECT_NEAR(e1, e0, 1e-12 * e0);
    else
      EXPECT_LT(e1, 0.99 * e0);
    EXPECT_LT((momentum() - p0).norm(), 1e-14 * p0.norm());
    // The impulse acts at the contact point, along the normal through it: no moment about it,
    // and so none about the origin either, given equal and opposite impulses.
    EXPECT_LT((angular_momentum() - l0).norm(), 1e-12 * l0.norm());
    EXPECT_NE(p.omega_body[0], Vec3(40, -25, 60));  // the off-centre impulse turned them
  }
}

TEST(HardCollision, AParticleThatOutrunsTheSkinStopsTheRun) {
  auto s = two_spheres(1.0, 1e-2);
  s->particles.add(0, 0, Vec3(0, 0, 0), Vec3(5, 0, 0));  // 5 cm a step, the skin 3 cm
  s->initialise();
  try {
    s->step();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step 0"), std::string::npos) << what;
    EXPECT_NE(what.find("dem.skin"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace shapeflow::dem

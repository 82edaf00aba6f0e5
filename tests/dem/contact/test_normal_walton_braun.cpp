// Hertz impacts and Walton-Braun restitution, through the whole DEM step.
#include <gtest/gtest.h>

#include "dem/contact/normal_hertz_damped.hpp"
#include "dem/contact/normal_model.hpp"
#include "tests/dem/dem_fixtures.hpp"

namespace shapeflow::dem {
namespace {

using test::radius;

struct Peaks {
  double overlap = 0, force = 0;
};

// Closed forms (Johnson, Contact Mechanics, 1985, sec. 11.1): a sphere on a rigid... here a wall of
// the same material, E* from both; effective mass m and radius R.
TEST(NormalWaltonBraun, ElasticSphereOnWallMatchesHertz) {
  const Material m = test::glass(1.0);
  const double speed = 0.5;
  auto system = test::sphere_system(m, "walton_braun", 2e-9);
  system->particles.add(0, 0, Vec3(0, 0, radius + 1e-7), Vec3(0, 0, -speed));
  system->initialise();
  const double mass = system->types()[0].mass;
  const PairProperties pp = mix(m, m);
  const double k = 4.0 / 3.0 * pp.effective_youngs * std::sqrt(radius);
  Peaks peak;
  long steps = 0, in_contact = 0;
  for (; steps < 10'000'000; ++steps) {
    system->step();
    const double overlap = radius - system->particles.position[0].z();
    if (system->contacts() > 0) {
      ++in_contact;
      peak.overlap = std::max(peak.overlap, overlap);
      peak.force = std::max(peak.force, system->particles.force[0].z());
    } else if (in_contact > 0)
      break;
  }
  const double exact_overlap = hertz_max_overlap(k, mass, speed);
  EXPECT_NEAR(peak.overlap, exact_overlap, 0.01 * exact_overlap);  // issue 3: within 1%
  const double exact_force = k * std::pow(exact_overlap, 1.5);
  EXPECT_NEAR(peak.force, exact_force, 0.01 * exact_force);
  const double exact_duration = hertz_duration(k, mass, speed);
  EXPECT_NEAR(in_contact * 2e-9, exact_duration, 0.01 * exact_duration);
  EXPECT_NEAR(system->particles.velocity[0].z(), speed, 1e-3 * speed);  // elastic
}

TEST(NormalWaltonBraun, TwoEqualSpheresHeadOnMatchHertz) {
  const Material m = test::glass(1.0);
  const double speed = 0.5;  // each, so the approach speed is 1 m/s
  auto system = test::sphere_system(m, "walton_braun", 2e-9, false);
  system->particles.add(0, 0, Vec3(0, 0, radius + 1e-7), Vec3(0, 0, -speed));
  system->particles.add(1, 0, Vec3(0, 0, -radius - 1e-7), Vec3(0, 0, speed));
  system->initialise();
  const double mass = 0.5 * system->types()[0].mass, r = 0.5 * radius;
  const double k = 4.0 / 3.0 * mix(m, m).effective_youngs * std::sqrt(r);
  double peak_overlap = 0, peak_force = 0;
  long in_contact = 0;
  for (long n = 0; n < 10'000'000; ++n) {
    system->step();
    // The DEM may reorder particles (by cell); the upper one is the one with the larger z.
    const auto& x = system->particles.position;
    const double gap = std::abs(x[0].z() - x[1].z());
    if (system->contacts() > 0) {
      ++in_contact;
      peak_overlap = std::max(peak_overlap, 2 * radius - gap);
      peak_force = std::max(peak_force, std::abs(system->particles.force[0].z()));
    } else if (in_contact > 0)
      break;
  }
  const double exact_overlap = hertz_max_overlap(k, mass, 2 * speed);
  EXPECT_NEAR(peak_overlap, exact_overlap, 0.01 * exact_overlap);
  EXPECT_NEAR(peak_force, k * std::pow(exact_overlap, 1.5),
              0.01 * k * std::pow(exact_overlap, 1.5));
  const double exact_duration = hertz_duration(k, mass, 2 * speed);
  EXPECT_NEAR(in_contact * 2e-9, exact_duration, 0.01 * exact_duration);
  // Momentum is conserved to rounding (Newton's third law in the pair loop).
  EXPECT_NEAR(system->energies().momentum.norm(), 0.0, 1e-12 * system->types()[0].mass * speed);
}

// Issue 3: the measured restitution equals the input within 1% for e from 0.1 to 1, both laws,
// sphere-wall and sphere-sphere.
TEST(NormalModels, MeasuredRestitutionEqualsInput) {
  for (const std::string law : {"walton_braun", "hertz_damped"})
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0})
      for (double speed : {0.1, 2.0}) {
        auto wall = test::sphere_system(test::glass(e), law, 2e-8);
        wall->particles.add(0, 0, Vec3(0, 0, radius + 1e-7), Vec3(0, 0, -speed));
        wall->initialise();
        test::run_through_contact(*wall);
        EXPECT_NEAR(wall->particles.velocity[0].z() / speed, e, 0.01 * e)
            << law << ", wall, e = " << e << ", v = " << speed;

        auto pair = test::sphere_system(test::glass(e), law, 2e-8, false);
        pair->particles.add(0, 0, Vec3(0, 0, radius + 1e-7), Vec3(0, 0, -speed));
        pair->particles.add(1, 0, Vec3(0, 0, -radius - 1e-7), Vec3(0, 0, speed));
        pair->initialise();
        test::run_through_contact(*pair);
        const double approach = 2 * speed;
        const auto& p = pair->particles;
        const int upper = p.position[0].z() > p.position[1].z() ? 0 : 1;
        const double separation = p.velocity[upper].z() - p.velocity[1 - upper].z();
        EXPECT_NEAR(separation / approach, e, 0.01 * e) << law << ", pair, e = " << e;
      }
}

TEST(NormalModels, ContactDurationEstimateMatchesTheImpact) {
  // The time-step check relies on the models' durations of the force pulse.
  for (const std::string law : {"walton_braun", "hertz_damped"})
    for (double e : {0.3, 0.9}) {
      const double speed = 0.5, dt = 1e-8;
      auto system = test::sphere_system(test::glass(e), law, dt);
      system->particles.add(0, 0, Vec3(0, 0, radius + 1e-9), Vec3(0, 0, -speed));
      system->initialise();
      const double mass = system->types()[0].mass;
      const PairProperties& pp = system->pair(0, 0);
      const double predicted = system->normal_model().contact_duration(
          system->normal_model().coefficients(pp, radius, mass), mass, e, speed);
      long pulse = 0;
      for (long n = 0; n < 1'000'000 && (pulse == 0 || system->particles.force[0].norm() > 0);
           ++n) {
        system->step();
        if (system->particles.force[0].norm() > 0) ++pulse;
      }
      EXPECT_NEAR(pulse * dt, predicted, 0.01 * predicted) << law << ", e = " << e;
      // The check of the time step uses the shortest pair; here the sphere-sphere pair.
      EXPECT_LE(system->steps_per_contact(speed), predicted / dt);
    }
}

TEST(NormalHertzDamped, DimensionlessImpactIsElasticWithoutDamping) {
  // alpha = 0 is Hertz: e = 1, duration (4/5) B(2/5, 1/2) (5/4)^(2/5) in units of delta*/v.
  const auto impact = NormalHertzDamped::dimensionless_impact(0.0);
  EXPECT_NEAR(impact.restitution, 1.0, 1e-6);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  EXPECT_NEAR(impact.duration, 0.8 * beta * std::pow(1.25, 0.4), 1e-4);
}

}  // namespace
}  // namespace shapeflow::dem

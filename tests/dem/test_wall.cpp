// Plates (rectangular walls) and removable walls: the geometry of the nearest point, a sphere that
// bounces off a plate's face or edge, and one that falls past it or through a removed wall.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "dem/wall.hpp"
#include "dem_fixtures.hpp"

namespace shapeflow::dem {
namespace {

// A 2 x 1 plate in z = 0 facing up.
Wall plate() {
  return make_rectangle("plate", Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 2, 1, 0);
}

TEST(Wall, NearestPointOverTheFaceIsThePlane) {
  double gap;
  Vec3 n;
  ASSERT_TRUE(plate().nearest(Vec3(0.5, 0.2, 0.3), gap, n));
  EXPECT_DOUBLE_EQ(gap, 0.3);
  EXPECT_EQ(n, Vec3::UnitZ());
  EXPECT_FALSE(plate().nearest(Vec3(0.5, 0.2, -0.3), gap, n)) << "the face is one-sided";
}

TEST(Wall, NearestPointBesideTheFaceIsOnAnEdgeOrCorner) {
  double gap;
  Vec3 n;
  ASSERT_TRUE(plate().nearest(Vec3(1.3, 0.0, 0.4), gap, n));  // beyond the edge x = 1
  EXPECT_NEAR(gap, 0.5, 1e-15);
  EXPECT_NEAR((n - Vec3(0.6, 0, 0.8)).norm(), 0, 1e-15);
  ASSERT_TRUE(plate().nearest(Vec3(1.3, 0.0, -0.4), gap, n)) << "an edge pushes from below too";
  EXPECT_NEAR(gap, 0.5, 1e-15);
  ASSERT_TRUE(plate().nearest(Vec3(1.2, 0.5 + 0.2, 0.2 * std::sqrt(2.0)), gap, n));  // corner
  EXPECT_NEAR(gap, 0.4, 1e-15);
}

TEST(Wall, EdgeDirectionAlongTheNormalIsRefused) {
  EXPECT_THROW(make_rectangle("bad", Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitZ(), 1, 1, 0), Error);
  EXPECT_THROW(make_rectangle("bad", Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0, 1, 0), Error);
}

std::unique_ptr<DemSystem> drop_on(const Wall& wall, const Vec3& start) {
  std::vector<ParticleType> types{
      make_particle_type("sphere", Sphere(test::radius), 1, test::density, 0)};
  DemSettings settings;
  settings.time_step = 2e-8;
  settings.gravity = Vec3::Zero();
  auto system = std::make_unique<DemSystem>(
      types, std::vector<Material>{test::glass(1.0)}, std::vector<Wall>{wall},
      Domain{Vec3::Constant(-0.1), Vec3::Constant(0.1), {false, false, false}},
      make_normal_model("walton_braun"), make_rotation_integrator("seelen_2016"), settings);
  system->particles.add(0, 0, start, Vec3(0, 0, -1), Quat::Identity());
  system->initialise();
  return system;
}

// An elastic (e = 1), frictionless sphere: the contact force is conservative whether it meets the
// face or an edge, so the rebound speed equals the impact speed (Hertz: no loss at e = 1). Off an
// edge the force is central about the edge line, so the angular momentum of the centre about that
// line is conserved exactly (whatever the stiffness), which fixes the rebound direction.
TEST(Wall, ElasticReboundOffTheFaceAndOffAnEdge) {
  const Wall w = make_rectangle("plate", Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0.01, 0.01, 0);
  for (const double x : {0.0, 0.005 + 0.5 * test::radius}) {  // face, then edge at 30 degrees
    auto system = drop_on(w, Vec3(x, 0, test::radius * 1.001));
    ASSERT_GT(test::run_through_contact(*system), 10) << "x = " << x;
    const Vec3 v = system->particles.velocity[0];
    EXPECT_NEAR(v.norm(), 1.0, 1e-6) << "x = " << x;
    if (x == 0) {
      EXPECT_NEAR(v.z(), 1.0, 1e-6);
    } else {
      const Vec3 edge(0.005, 0, 0);
      const double before = Vec3(x, 0, test::radius * 1.001).cross(Vec3(0, 0, -1)).y();
      const double after = (system->particles.position[0] - edge).cross(v).y();
      EXPECT_NEAR(after, before - edge.cross(Vec3(0, 0, -1)).y(), 1e-6 * test::radius);
      EXPECT_GT(v.x(), 0.5) << "deflected away from the plate";
    }
  }
}

TEST(Wall, SphereBesideAPlateFallsPast) {
  const Wall w = make_rectangle("plate", Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0.01, 0.01, 0);
  auto system = drop_on(w, Vec3(0.005 + 1.01 * test::radius, 0, 2 * test::radius));
  for (int n = 0; n < 500'000; ++n) system->step();  // 1 cm of fall
  EXPECT_EQ(system->particles.velocity[0], Vec3(0, 0, -1));
}

TEST(Wall, RemovedWallLetsTheSphereThrough) {
  Wall floor{"shutter", Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), 0};
  floor.removed_at = 1e-3;
  auto system = drop_on(floor, Vec3(0, 0, test::radius + 0.5e-3));  // reaches it at 0.5 ms
  test::run_through_contact(*system);
  EXPECT_LT(system->time(), 1e-3);
  EXPECT_NEAR(system->particles.velocity[0].z(), 1.0, 1e-6);  // bounced while present
  while (system->time() < 1e-3) system->step();
  system->particles.velocity[0] = Vec3(0, 0, -1);
  while (system->time() < 4e-3) system->step();
  EXPECT_EQ(system->contacts(), 0);
  EXPECT_LT(system->particles.position[0].z(), 0) << "the removed wall no longer holds it";
}

}  // namespace
}  // namespace shapeflow::dem

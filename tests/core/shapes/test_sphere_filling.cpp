// Multi-sphere fillings: the figures the issue asks for, and that errors fall as N grows.
#include <gtest/gtest.h>

#include "core/shapes/filling_quality.hpp"
#include "core/shapes/primitives.hpp"
#include "core/shapes/sphere_filling.hpp"

namespace shapeflow {
namespace {

TEST(SphereFilling, SpheroidAspectRatio2p5MeetsTheVolumeTargets) {
  const Spheroid s = Spheroid::from_d_eq(1.0, 2.5);
  // Issue 2: volume error under 5% with 8 spheres and under 1% with 32.
  const FillingQuality eight = assess_filling(s, fill_with_spheres(s, 8), 160);
  EXPECT_LT(std::abs(eight.volume_error), 0.05);
  const FillingQuality many = assess_filling(s, fill_with_spheres(s, 32), 160);
  EXPECT_LT(std::abs(many.volume_error), 0.01);
  // The sampling grid resolves these figures: its own error on the body is far smaller.
  EXPECT_LT(std::abs(many.sampling_error), 1e-3);
}

TEST(SphereFilling, ErrorsFallAsTheNumberOfSpheresGrows) {
  for (const auto& [name, shape] : std::vector<std::pair<std::string, std::shared_ptr<Shape>>>{
           {"prolate", std::make_shared<Spheroid>(Spheroid::from_d_eq(1.0, 2.5))},
           {"fibre", std::make_shared<Cylinder>(Cylinder::from_d_eq(1.0, 5.0))},
           {"disc", std::make_shared<Cylinder>(Cylinder::from_d_eq(1.0, 0.2))}}) {
    double previous_mismatch = 1e300, previous_distance = 1e300;
    for (int n : {2, 8, 32}) {
      const FillingQuality q = assess_filling(*shape, fill_with_spheres(*shape, n), 120);
      EXPECT_LT(q.symmetric_difference, previous_mismatch) << name << ", " << n << " spheres";
      EXPECT_LT(q.max_distance, previous_distance) << name << ", " << n << " spheres";
      previous_mismatch = q.symmetric_difference;
      previous_distance = q.max_distance;
    }
  }
}

TEST(SphereFilling, OneSphereIsTheVolumeEquivalentSphere) {
  const Spheroid s = Spheroid::from_d_eq(1.0, 2.5);
  const auto spheres = fill_with_spheres(s, 1);
  ASSERT_EQ(spheres.size(), 1u);
  EXPECT_NEAR(spheres[0].radius, 0.5, 1e-15);
}

TEST(SphereFilling, AFilledSphereIsExactWithOneSphere) {
  const Sphere s(0.5);
  const FillingQuality q = assess_filling(s, fill_with_spheres(s, 1), 160);
  EXPECT_EQ(q.volume_error, q.sampling_error);  // the same sampled set
  EXPECT_LT(q.max_distance, 1e-12);
}

TEST(SphereFilling, UnionDistanceIsExactOutside) {
  const std::vector<SubSphere> spheres{{Vec3(0, 0, -1), 1.0}, {Vec3(0, 0, 1), 1.0}};
  EXPECT_NEAR(union_signed_distance(spheres, Vec3(0, 0, 3)), 1.0, 1e-15);
  EXPECT_NEAR(union_signed_distance(spheres, Vec3(2, 0, 1)), 1.0, 1e-15);
  EXPECT_NEAR(union_signed_distance(spheres, Vec3(0, 0, 1)), -1.0, 1e-15);
}

}  // namespace
}  // namespace shapeflow

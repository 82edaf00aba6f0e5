// IBM markers on shapes of revolution: weights, spacing, placement and normals.
#include <gtest/gtest.h>

#include <memory>

#include "core/geometry/nearest_neighbour.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {
namespace {

std::vector<std::unique_ptr<RevolvedShape>> paper_shapes() {
  std::vector<std::unique_ptr<RevolvedShape>> shapes;
  shapes.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 2.5)));
  shapes.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 1.25)));
  shapes.push_back(std::make_unique<Cylinder>(Cylinder::from_d_eq(1.0, 0.2)));  // disc
  shapes.push_back(std::make_unique<Cylinder>(Cylinder::from_d_eq(1.0, 5.0)));  // fibre
  return shapes;
}

TEST(RevolvedShapeMarkers, WeightsSumToExactArea) {
  auto shapes = paper_shapes();
  shapes.push_back(std::make_unique<Sphere>(0.5));
  shapes.push_back(std::make_unique<Spherocylinder>(Spherocylinder::from_d_eq(1.0, 3.0)));
  shapes.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 0.3)));
  for (const auto& s : shapes)
    for (double resolution : {8.0, 16.0, 32.0}) {
      const auto markers = s->surface_markers(1.0 / resolution);
      double sum = 0;
      for (double a : markers.area) sum += a;
      const double exact = s->mass_properties().area;
      EXPECT_NEAR(sum, exact, 1e-10 * exact)
          << s->kind() << " d/h = " << resolution;  // issue: 1e-10
    }
}

TEST(RevolvedShapeMarkers, SpacingWithinTwentyPercentOfH) {
  for (const auto& s : paper_shapes())
    for (double resolution : {16.0, 32.0}) {
      const double h = s->mass_properties().d_eq() / resolution;
      const auto markers = s->surface_markers(h);
      const auto nearest = nearest_neighbour_distances(markers.position, h);
      for (std::size_t i = 0; i < nearest.size(); ++i) {
        EXPECT_GE(nearest[i], 0.8 * h) << s->kind() << " marker " << i;
        EXPECT_LE(nearest[i], 1.2 * h) << s->kind() << " marker " << i;
      }
      // The marker count is the area over h^2 to within the same tolerance.
      const double expected = s->mass_properties().area / (h * h);
      EXPECT_NEAR(double(markers.size()), expected, 0.2 * expected) << s->kind();
    }
}

TEST(RevolvedShapeMarkers, OnTheSurfaceWithOutwardUnitNormals) {
  for (const auto& s : paper_shapes()) {
    const double h = s->mass_properties().d_eq() / 16;
    const auto markers = s->surface_markers(h);
    for (std::size_t i = 0; i < markers.size(); ++i) {
      EXPECT_NEAR(s->signed_distance(markers.position[i]), 0.0, 1e-12) << s->kind();
      EXPECT_NEAR(markers.normal[i].norm(), 1.0, 1e-12);
      const double step = 1e-3 * h;
      EXPECT_GT(s->signed_distance(markers.position[i] + step * markers.normal[i]), 0.0);
      EXPECT_LT(s->signed_distance(markers.position[i] - step * markers.normal[i]), 0.0);
    }
  }
}

TEST(RevolvedShapeMarkers, AreWeightsOfASecondOrderSurfaceQuadrature) {
  // Divergence theorem: the integral of n dA over a closed surface vanishes (here by symmetry, to
  // rounding), and the integral of x . n dA is 3V. On smooth surfaces the markers are a second
  // order quadrature. (On a cylinder's rim the normal jumps; the rim band straddles both faces and
  // its bisecting normal makes that integrand first order there.)
  std::vector<std::unique_ptr<RevolvedShape>> smooth;
  smooth.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 2.5)));
  smooth.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 1.25)));
  smooth.push_back(std::make_unique<Spheroid>(Spheroid::from_d_eq(1.0, 0.4)));
  smooth.push_back(std::make_unique<Spherocylinder>(Spherocylinder::from_d_eq(1.0, 3.0)));
  for (const auto& s : smooth) {
    const MassProperties exact = s->mass_properties();
    std::vector<double> error;
    for (double resolution : {16.0, 32.0, 64.0}) {
      const auto markers = s->surface_markers(exact.d_eq() / resolution);
      Vec3 closure = Vec3::Zero();
      double flux = 0;
      for (std::size_t i = 0; i < markers.size(); ++i) {
        closure += markers.area[i] * markers.normal[i];
        flux += markers.area[i] * markers.position[i].dot(markers.normal[i]);
      }
      EXPECT_LT(closure.norm(), 1e-12 * exact.area) << s->kind();
      error.push_back(std::abs(flux / 3.0 - exact.volume) / exact.volume);
    }
    EXPECT_GT(std::log2(error[1] / error[2]), 1.8)
        << s->kind() << ": " << error[1] << " " << error[2];
  }
}

}  // namespace
}  // namespace shapeflow

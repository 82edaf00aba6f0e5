// Mass properties of the primitives: the closed forms against an independent Gauss-Legendre
// quadrature of the meridian (Pappus-Guldin) and against exact symbolic values.
#include <gtest/gtest.h>

#include "core/shapes/primitives.hpp"

namespace shapeflow {
namespace {

constexpr double tight = 1e-12;  // issue: closed forms to 1e-12 relative

void expect_closed_form_matches_quadrature(const RevolvedShape& s) {
  const MassProperties exact = s.mass_properties(), q = s.quadrature_mass_properties();
  EXPECT_NEAR(exact.volume, q.volume, tight * exact.volume) << s.kind();
  EXPECT_NEAR(exact.area, q.area, tight * exact.area) << s.kind();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(exact.inertia_per_density(i, i), q.inertia_per_density(i, i),
                tight * exact.inertia_per_density(i, i))
        << s.kind() << " axis " << i;
  EXPECT_NEAR(q.centre_of_mass.norm(), 0.0, tight * exact.d_eq());
}

TEST(Primitives, ClosedFormsMatchQuadratureOverAspectRatios) {
  for (double lambda :
       {0.1, 0.2, 0.5, 0.999, 1 - 1e-7, 1.0, 1 + 1e-7, 1.0001, 1.25, 2.5, 5.0, 10.0}) {
    expect_closed_form_matches_quadrature(Spheroid::from_d_eq(1e-3, lambda));
    expect_closed_form_matches_quadrature(Cylinder::from_d_eq(1e-3, lambda));
    if (lambda >= 1.0)
      expect_closed_form_matches_quadrature(Spherocylinder::from_d_eq(1e-3, lambda));
  }
  expect_closed_form_matches_quadrature(Sphere(0.37));
}

TEST(Primitives, SpheroidAreaAgainstExactValues) {
  // a = 1, c = 2: e = sqrt(3)/2, asin e = pi/3, so A = 2 pi (1 + 4 pi / (3 sqrt 3)).
  EXPECT_NEAR(Spheroid(1, 2).mass_properties().area, 2 * pi * (1 + 4 * pi / (3 * std::sqrt(3.0))),
              1e-14 * 21.5);
  // a = 2, c = 1: atanh(sqrt(3)/2) = ln(2 + sqrt 3), so A = 8 pi (1 + ln(2 + sqrt 3) / (2 sqrt 3)).
  EXPECT_NEAR(Spheroid(2, 1).mass_properties().area,
              8 * pi * (1 + std::log(2 + std::sqrt(3.0)) / (2 * std::sqrt(3.0))), 1e-14 * 35.0);
  // Near the sphere, where series replace asin(e)/e and atanh(e)/e: the ellipsoid's area is
  // symmetric in its three semi-axes and 8 pi r under uniform growth, so dA/dc = 8 pi / 3 and
  // dA/da = 16 pi / 3 (a counts twice); the remainder is O(eps^2).
  const double eps = 1e-7;
  EXPECT_NEAR(Spheroid(1, 1 + eps).mass_properties().area, 4 * pi * (1 + 2 * eps / 3), 1e-13);
  EXPECT_NEAR(Spheroid(1 + eps, 1).mass_properties().area, 4 * pi * (1 + 4 * eps / 3), 1e-13);
}

TEST(Primitives, SizeByVolumeEquivalentDiameter) {
  for (double lambda : {0.2, 1.25, 2.5, 5.0}) {
    EXPECT_NEAR(Spheroid::from_d_eq(2e-3, lambda).mass_properties().d_eq(), 2e-3, 1e-17);
    EXPECT_NEAR(Cylinder::from_d_eq(2e-3, lambda).mass_properties().d_eq(), 2e-3, 1e-17);
    EXPECT_NEAR(Spherocylinder::from_d_eq(2e-3, lambda + 1).mass_properties().d_eq(), 2e-3, 1e-17);
  }
  EXPECT_NEAR(Sphere::from_d_eq(1.0).mass_properties().sphericity(), 1.0, 1e-15);
  // A cylinder with H = 2R: V = 2 pi R^3, A = 6 pi R^2, so sphericity = 12^(2/3) / 6 = 0.8736.
  EXPECT_NEAR(Cylinder::from_d_eq(1.0, 1.0).mass_properties().sphericity(), std::cbrt(144.0) / 6.0,
              1e-14);
}

TEST(Primitives, SignedDistanceAtKnownPoints) {
  const Spheroid prolate(1.0, 2.5), oblate(2.0, 0.5);
  EXPECT_NEAR(prolate.signed_distance({0, 0, 3.5}), 1.0, 1e-14);
  EXPECT_NEAR(prolate.signed_distance({2.0, 0, 0}), 1.0, 1e-14);
  EXPECT_NEAR(prolate.signed_distance({0, 0, 0}), -1.0, 1e-14);
  EXPECT_NEAR(oblate.signed_distance({0, 0, 0}), -0.5, 1e-14);
  EXPECT_NEAR(oblate.signed_distance({0, 3.0, 0}), 1.0, 1e-14);
  const Cylinder cylinder(1.0, 2.0);
  EXPECT_NEAR(cylinder.signed_distance({2.0, 0, 2.0}), std::sqrt(2.0), 1e-14);  // off the rim
  EXPECT_NEAR(cylinder.signed_distance({0.5, 0, 0.8}), -0.2, 1e-14);
  const Spherocylinder capsule(1.0, 2.0);
  EXPECT_NEAR(capsule.signed_distance({0, 0, 3.0}), 1.0, 1e-14);
  EXPECT_NEAR(capsule.signed_distance({1.5, 0, 0.3}), 0.5, 1e-14);
}

TEST(Primitives, SpheroidDistanceAgainstBruteForce) {
  // The distance to a dense sampling of the meridian ellipse bounds the exact one from above and
  // converges to it at second order in the sampling step.
  const Spheroid s(1.0, 2.5);
  for (const Vec3& x :
       {Vec3(1.3, 0.2, 1.9), Vec3(0.1, 0.3, 0.4), Vec3(3, 1, -4), Vec3(0.9, 0, 0.1)}) {
    const double rho = std::hypot(x.x(), x.y());
    double best = 1e300;
    const int n = 400000;
    for (int i = 0; i <= n; ++i) {
      const double q = pi * i / n;
      best = std::min(best, std::hypot(rho - std::sin(q), x.z() - 2.5 * std::cos(q)));
    }
    EXPECT_NEAR(std::abs(s.signed_distance(x)), best, 1e-9);
    EXPECT_EQ(s.signed_distance(x) < 0, s.contains(x));
  }
}

}  // namespace
}  // namespace shapeflow

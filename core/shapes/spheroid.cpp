#include <cmath>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {

Spheroid::Spheroid(double a, double c) : a_(a), c_(c) {
  if (!(a > 0) || !(c > 0)) throw Error("spheroid semi-axes must be positive");
}

// V = 4/3 pi a^2 c = pi d^3 / 6 with c = lambda a.
Spheroid Spheroid::from_d_eq(double d_eq, double aspect_ratio) {
  const double a = 0.5 * d_eq * std::cbrt(1.0 / aspect_ratio);
  return Spheroid(a, aspect_ratio * a);
}

std::vector<std::pair<std::string, double>> Spheroid::dimensions() const {
  return {{"semi_axis_equatorial", a_}, {"semi_axis_polar", c_}};
}

namespace {
// Surface area of a spheroid (e.g. Beyer, CRC Standard Mathematical Tables): prolate
// A = 2 pi a^2 (1 + c/(a e) asin e), e^2 = 1 - a^2/c^2; oblate A = 2 pi a^2 (1 + (1-e^2)/e atanh
// e), e^2 = 1 - c^2/a^2. Near the sphere the ratios asin(e)/e, atanh(e)/e are taken from their
// series.
double spheroid_area(double a, double c) {
  if (c > a) {
    const double e = std::sqrt(1.0 - (a * a) / (c * c));
    const double e2 = e * e;
    const double ratio =
        e < 1e-3 ? 1 + e2 / 6 + 3 * e2 * e2 / 40 + 5 * e2 * e2 * e2 / 112 : std::asin(e) / e;
    return 2 * pi * a * a * (1 + c / a * ratio);
  }
  const double e = std::sqrt(1.0 - (c * c) / (a * a));
  const double e2 = e * e;
  const double ratio = e < 1e-3 ? 1 + e2 / 3 + e2 * e2 / 5 + e2 * e2 * e2 / 7 : std::atanh(e) / e;
  return 2 * pi * a * a * (1 + (1 - e2) * ratio);
}
}  // namespace

// I_zz = 2/5 m a^2, I_xx = I_yy = 1/5 m (a^2 + c^2).
MassProperties Spheroid::mass_properties() const {
  MassProperties m;
  m.volume = 4.0 / 3.0 * pi * a_ * a_ * c_;
  m.area = spheroid_area(a_, c_);
  const double transverse = 0.2 * m.volume * (a_ * a_ + c_ * c_);
  m.inertia_per_density = Vec3(transverse, transverse, 0.4 * m.volume * a_ * a_).asDiagonal();
  return m;
}

bool Spheroid::contains(const Vec3& x) const {
  return (x.x() * x.x() + x.y() * x.y()) / (a_ * a_) + x.z() * x.z() / (c_ * c_) < 1.0;
}

double Spheroid::signed_distance(const Vec3& x) const {
  const double rho = std::hypot(x.x(), x.y()), z = std::abs(x.z());
  const double d =
      a_ >= c_ ? distance_to_ellipse(a_, c_, rho, z) : distance_to_ellipse(c_, a_, z, rho);
  return contains(x) ? -d : d;
}

std::vector<MeridianSegment> Spheroid::meridian() const {
  return {elliptic_arc(a_, c_, 0.0, 0.0, pi)};
}

namespace {
double robust_length(double v0, double v1) {
  const double m = std::max(std::abs(v0), std::abs(v1));
  if (m == 0) return 0;
  return m * std::hypot(v0 / m, v1 / m);
}

// Root s of (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 = 1 by bisection (Eberly 2013, GetRoot).
double ellipse_root(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1, s1 = g < 0 ? 0 : robust_length(n0, z1) - 1, s = 0;
  for (int i = 0; i < 1100; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1);
    g = ratio0 * ratio0 + ratio1 * ratio1 - 1;
    if (g > 0)
      s0 = s;
    else if (g < 0)
      s1 = s;
    else
      break;
  }
  return s;
}
}  // namespace

double distance_to_ellipse(double e0, double e1, double y0, double y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
      if (g == 0) return 0;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double s = ellipse_root(r0, z0, z1, g);
      const double x0 = r0 * y0 / (s + r0), x1 = y1 / (s + 1);
      return std::hypot(x0 - y0, x1 - y1);
    }
    return std::abs(y1 - e1);
  }
  const double numerator = e0 * y0, denominator = e0 * e0 - e1 * e1;
  if (numerator < denominator) {
    const double xde0 = numerator / denominator;
    const double x0 = e0 * xde0, x1 = e1 * std::sqrt(1 - xde0 * xde0);
    return std::hypot(x0 - y0, x1);
  }
  return std::abs(y0 - e0);
}

}  // namespace shapeflow

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {

Spherocylinder::Spherocylinder(double radius, double cylinder_length)
    : radius_(radius), length_(cylinder_length) {
  if (!(radius > 0) || !(cylinder_length >= 0))
    throw Error("spherocylinder radius must be positive and its length non-negative");
}

// Aspect ratio lambda = (L + 2R) / (2R) >= 1; V = pi R^2 L + 4/3 pi R^3 = pi R^3 (2 lambda - 2/3).
Spherocylinder Spherocylinder::from_d_eq(double d_eq, double aspect_ratio) {
  const double radius = d_eq * std::cbrt(1.0 / (12.0 * aspect_ratio - 4.0));
  return Spherocylinder(radius, 2.0 * radius * (aspect_ratio - 1.0));
}

std::vector<std::pair<std::string, double>> Spherocylinder::dimensions() const {
  return {{"radius", radius_}, {"cylinder_length", length_}};
}

// Cylinder of mass m_c plus two hemispheres of total mass m_s, each hemisphere's centre of mass at
// 3R/8 beyond the cylinder's end: I_zz = m_c R^2/2 + 2/5 m_s R^2,
// I_xx = m_c (L^2/12 + R^2/4) + m_s (2R^2/5 + L^2/4 + 3 L R / 8).
MassProperties Spherocylinder::mass_properties() const {
  MassProperties m;
  const double r = radius_, l = length_, r2 = r * r;
  const double v_cylinder = pi * r2 * l, v_sphere = 4.0 / 3.0 * pi * r2 * r;
  m.volume = v_cylinder + v_sphere;
  m.area = 2 * pi * r * l + 4 * pi * r2;
  const double axial = 0.5 * v_cylinder * r2 + 0.4 * v_sphere * r2;
  const double transverse = v_cylinder * (l * l / 12.0 + r2 / 4.0) +
                            v_sphere * (0.4 * r2 + l * l / 4.0 + 3.0 * l * r / 8.0);
  m.inertia_per_density = Vec3(transverse, transverse, axial).asDiagonal();
  return m;
}

double Spherocylinder::signed_distance(const Vec3& x) const {
  const double h = 0.5 * length_;
  return (x - Vec3(0, 0, std::clamp(x.z(), -h, h))).norm() - radius_;
}

std::vector<MeridianSegment> Spherocylinder::meridian() const {
  const double r = radius_, h = 0.5 * length_;
  if (length_ == 0) return {elliptic_arc(r, r, 0.0, 0.0, pi)};
  return {elliptic_arc(r, r, h, 0.0, 0.5 * pi), straight_segment({r, h}, {r, -h}),
          elliptic_arc(r, r, -h, 0.5 * pi, pi)};
}

}  // namespace shapeflow

#include <cmath>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {

Cylinder::Cylinder(double radius, double length) : radius_(radius), length_(length) {
  if (!(radius > 0) || !(length > 0)) throw Error("cylinder radius and length must be positive");
}

// Aspect ratio lambda = H / (2R); V = pi R^2 H = 2 pi lambda R^3 = pi d^3 / 6.
Cylinder Cylinder::from_d_eq(double d_eq, double aspect_ratio) {
  const double radius = d_eq * std::cbrt(1.0 / (12.0 * aspect_ratio));
  return Cylinder(radius, 2.0 * aspect_ratio * radius);
}

std::vector<std::pair<std::string, double>> Cylinder::dimensions() const {
  return {{"radius", radius_}, {"length", length_}};
}

// V = pi R^2 H, A = 2 pi R (R + H), I_zz = m R^2 / 2, I_xx = m (3 R^2 + H^2) / 12.
MassProperties Cylinder::mass_properties() const {
  MassProperties m;
  const double r2 = radius_ * radius_;
  m.volume = pi * r2 * length_;
  m.area = 2 * pi * radius_ * (radius_ + length_);
  const double transverse = m.volume * (3 * r2 + length_ * length_) / 12.0;
  m.inertia_per_density = Vec3(transverse, transverse, 0.5 * m.volume * r2).asDiagonal();
  return m;
}

double Cylinder::signed_distance(const Vec3& x) const {
  const double dr = std::hypot(x.x(), x.y()) - radius_, dz = std::abs(x.z()) - 0.5 * length_;
  return std::min(std::max(dr, dz), 0.0) + std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
}

std::vector<MeridianSegment> Cylinder::meridian() const {
  const double r = radius_, h = 0.5 * length_;
  return {straight_segment({0, h}, {r, h}), straight_segment({r, h}, {r, -h}),
          straight_segment({r, -h}, {0, -h})};
}

}  // namespace shapeflow

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {

Sphere::Sphere(double radius) : radius_(radius) {
  if (!(radius > 0)) throw Error("sphere radius must be positive");
}

std::vector<std::pair<std::string, double>> Sphere::dimensions() const {
  return {{"radius", radius_}};
}

// V = 4/3 pi R^3, A = 4 pi R^2, I = 2/5 m R^2.
MassProperties Sphere::mass_properties() const {
  MassProperties m;
  m.volume = 4.0 / 3.0 * pi * std::pow(radius_, 3);
  m.area = 4.0 * pi * radius_ * radius_;
  m.inertia_per_density = Mat3::Identity() * 0.4 * m.volume * radius_ * radius_;
  return m;
}

double Sphere::signed_distance(const Vec3& x) const {
  return x.norm() - radius_;
}

std::vector<MeridianSegment> Sphere::meridian() const {
  return {elliptic_arc(radius_, radius_, 0.0, 0.0, pi)};
}

}  // namespace shapeflow

#pragma once
// Eigen types used across the code, with the names the rest of the code reads.
#include <Eigen/Dense>
#include <numbers>

namespace shapeflow {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double pi = std::numbers::pi;

// Diameter of the sphere of volume V: d_eq = (6 V / pi)^(1/3).
inline double volume_equivalent_diameter(double volume) {
  return std::cbrt(6.0 * volume / pi);
}

// Wadell's sphericity: area of the volume-equivalent sphere over the body's area.
inline double sphericity(double volume, double area) {
  const double d = volume_equivalent_diameter(volume);
  return pi * d * d / area;
}

}  // namespace shapeflow

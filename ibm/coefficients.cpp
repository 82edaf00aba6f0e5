#include "ibm/coefficients.hpp"

#include <cmath>

#include "core/error.hpp"

namespace shapeflow::ibm {

FlowFrame flow_frame(const Vec3& u, const Vec3& axis, const Vec3& fallback_normal) {
  if (!(u.norm() > 0)) throw Error("the coefficients need a non-zero relative velocity");
  FlowFrame f;
  f.stream = u.normalized();
  // The axis is a line: fold it to lean downstream, so that phi lies in [0, 90].
  const Vec3 a = axis.dot(f.stream) < 0 ? Vec3(-axis) : axis;
  Vec3 side = -(a - a.dot(f.stream) * f.stream);
  // Aligned with or across the stream there is no such side: the fallback plane.
  if (side.norm() < 1e-9 * a.norm() || std::abs(a.dot(f.stream)) < 1e-9 * a.norm())
    side = f.stream.cross(fallback_normal);
  f.lift = side.normalized();
  f.normal = f.lift.cross(f.stream);
  return f;
}

Coefficients translation_coefficients(const Vec3& force, const Vec3& torque, const Vec3& u,
                                      const Vec3& axis, double d) {
  const FlowFrame f = flow_frame(u, axis);
  const double q = 0.5 * u.squaredNorm();
  Coefficients c;
  c.drag = force.dot(f.stream) / (q * pi * d * d / 4);
  c.lift = force.dot(f.lift) / (q * pi * d * d / 4);
  c.pitching = torque.dot(f.normal) / (q * pi * d * d * d / 8);
  return c;
}

double rotational_coefficient(const Vec3& torque, const Vec3& omega, double d) {
  if (!(omega.norm() > 0)) throw Error("the rotational coefficient needs a rotation");
  return -torque.dot(omega.normalized()) / (0.5 * std::pow(d / 2, 5) * omega.squaredNorm());
}

double angle_of_attack(const Vec3& u, const Vec3& axis) {
  const double c = std::abs(u.normalized().dot(axis.normalized()));
  return std::acos(std::min(1.0, c)) * 180 / pi;
}

}  // namespace shapeflow::ibm

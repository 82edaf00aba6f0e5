#include "dem/rotation/seelen_2016.hpp"

namespace shapeflow::dem {

Vec3 Seelen2016::initial_omega(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                               double dt) const {
  // w(-1/2) from w(0) by a backward half step.
  const Vec3 t_body = s.orientation.conjugate() * torque;
  return s.omega_body - 0.5 * dt * angular_acceleration(inertia, s.omega_body, t_body);
}

Vec3 Seelen2016::omega_now(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                           double dt) const {
  const Vec3 t_body = s.orientation.conjugate() * torque;
  return s.omega_body + 0.5 * dt * angular_acceleration(inertia, s.omega_body, t_body);
}

void Seelen2016::advance(RotationState& s, const Vec3& inertia, const Vec3& torque,
                         double dt) const {
  const Quat& q = s.orientation;
  const Vec3 t_body = q.conjugate() * torque;
  const Vec3 w_now = s.omega_body + 0.5 * dt * angular_acceleration(inertia, s.omega_body, t_body);
  const Vec3 w_next = s.omega_body + dt * angular_acceleration(inertia, w_now, t_body);
  const Quat q_half = rotation_quaternion(q * w_now, 0.25 * dt) * q;
  s.orientation = rotation_quaternion(q_half * w_next, 0.5 * dt) * q;
  s.omega_body = w_next;
}

}  // namespace shapeflow::dem

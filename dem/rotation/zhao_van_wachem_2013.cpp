#include "dem/rotation/zhao_van_wachem_2013.hpp"

namespace shapeflow::dem {

void ZhaoVanWachem2013::advance(RotationState& s, const Vec3& inertia, const Vec3& torque,
                                double dt) const {
  const Quat& q0 = s.orientation;
  const Vec3& w0 = s.omega_body;
  // dw_b0 = I^-1 (t_b - w_b x I w_b), the torque taken to the body frame by q0.
  const Vec3 dw0 = angular_acceleration(inertia, w0, q0.conjugate() * torque);
  const Vec3 w_quarter = w0 + 0.25 * dt * dw0;
  const Vec3 w_half = w0 + 0.5 * dt * dw0;
  // q'(1/2) = [cos(|w(1/4)| dt/4), sin(|w(1/4)| dt/4) w/|w|] q0, w(1/4) in the world frame.
  const Quat q_half = rotation_quaternion(q0 * w_quarter, 0.25 * dt) * q0;
  const Vec3 dw_half = angular_acceleration(inertia, w_half, q_half.conjugate() * torque);
  // q1 = [cos(|w(1/2)| dt/2), sin(|w(1/2)| dt/2) w/|w|] q0, w(1/2) taken to the world by q'(1/2).
  s.orientation = rotation_quaternion(q_half * w_half, 0.5 * dt) * q0;
  s.omega_body = w0 + dt * dw_half;
}

}  // namespace shapeflow::dem

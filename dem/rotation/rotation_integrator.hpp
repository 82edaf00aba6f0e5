#pragma once
// Rotation of a rigid body on a unit quaternion, with the angular velocity in the body frame
// (principal axes, so the inertia is a diagonal). One class per scheme, chosen by name.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::dem {

struct RotationState {
  Quat orientation = Quat::Identity();  // body to world
  Vec3 omega_body = Vec3::Zero();       // as the scheme stores it (see below)
};

// Euler's equations in body space (paper eq 5): I dw/dt = t - w x I w.
inline Vec3 angular_acceleration(const Vec3& inertia, const Vec3& omega, const Vec3& torque) {
  return (torque - omega.cross(inertia.cwiseProduct(omega))).cwiseQuotient(inertia);
}

// The unit quaternion [cos(|w| h), sin(|w| h) w/|w|]: a rotation by the angle 2 |w| h about w.
// A step turns a body by a small angle x = |w| h (below 1e-3 for a grain spinning at 100 rad/s
// with dt = 1e-5 s): there cos x and sin x / x are their Taylor series to x^6, whose first
// omitted terms (x^8/8! and x^8/9!) are below 2.5e-21 for x < 1e-2, so the quaternion is as
// unit as the library's sin and cos make it, without a root, a division or the two functions.
inline Quat rotation_quaternion(const Vec3& omega, double h) {
  const double x2 = omega.squaredNorm() * h * h;
  if (x2 == 0) return Quat::Identity();  // a grain not yet touched: most of a pour's first steps
  if (x2 < 1e-4) {
    const double cos_x = 1 - x2 * (1.0 / 2 - x2 * (1.0 / 24 - x2 * (1.0 / 720)));
    const double sinc_x = 1 - x2 * (1.0 / 6 - x2 * (1.0 / 120 - x2 * (1.0 / 5040)));
    const Vec3 axis = (sinc_x * h) * omega;
    return Quat(cos_x, axis.x(), axis.y(), axis.z());
  }
  const double x = std::sqrt(x2);
  const Vec3 axis = (std::sin(x) / x * h) * omega;
  return Quat(std::cos(x), axis.x(), axis.y(), axis.z());
}

class RotationIntegrator {
 public:
  virtual ~RotationIntegrator() = default;
  virtual std::string name() const = 0;
  // Converts the angular velocity at t = 0 into what the scheme stores (a leapfrog scheme keeps
  // it half a step behind).
  virtual Vec3 initial_omega(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                             double dt) const;
  // The angular velocity at the current step, for output and energies.
  virtual Vec3 omega_now(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                         double dt) const;
  // One step under the world-frame torque evaluated at the current positions and orientations.
  virtual void advance(RotationState& s, const Vec3& inertia, const Vec3& torque,
                       double dt) const = 0;
};

using RotationIntegratorPtr = std::unique_ptr<RotationIntegrator>;

std::vector<std::string> rotation_integrator_names();
RotationIntegratorPtr make_rotation_integrator(const std::string& name);

}  // namespace shapeflow::dem

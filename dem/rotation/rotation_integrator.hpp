#pragma once
// Rotation of a rigid body on a unit quaternion, with the angular velocity in the body frame
// (principal axes, so the inertia is a diagonal). One class per scheme, chosen by name.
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
Quat rotation_quaternion(const Vec3& omega, double h);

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

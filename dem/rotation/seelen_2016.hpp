#pragma once
#include "dem/rotation/rotation_integrator.hpp"

namespace shapeflow::dem {

// Leapfrog variant after Seelen, Padding & Kuipers 2016 (Acta Mech.,
// doi 10.1007/s00707-016-1670-x): the body angular velocity lives at half steps, the torque is
// evaluated once per step at the whole-step orientation, and every quantity is used at the time it
// belongs to, which makes the scheme second order with one force evaluation per step.
//   w(n)      = w(n-1/2) + dt/2 I^-1 (t_b(n) - w(n-1/2) x I w(n-1/2))     predictor
//   w(n+1/2)  = w(n-1/2) + dt   I^-1 (t_b(n) - w(n) x I w(n))
//   q(n+1/2)  = [cos(|w(n)| dt/4), sin(..) w/|w|] q(n)                    w(n) in the world frame
//   q(n+1)    = [cos(|w(n+1/2)| dt/2), sin(..) w/|w|] q(n)                taken to the world by
//   q(n+1/2)
class Seelen2016 final : public RotationIntegrator {
 public:
  std::string name() const override { return "seelen_2016"; }
  Vec3 initial_omega(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                     double dt) const override;
  Vec3 omega_now(const RotationState& s, const Vec3& inertia, const Vec3& torque,
                 double dt) const override;
  void advance(RotationState& s, const Vec3& inertia, const Vec3& torque, double dt) const override;
};

}  // namespace shapeflow::dem

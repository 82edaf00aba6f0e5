#pragma once
// Jeffery's (1922) torque on a spheroid in creeping linear flow, the model of the fibre-channel
// literature (Zhang et al. 2001, Marchioli et al. 2010), in the body frame (z along the axis):
//   T_x = K_t (Omega_x - beta E_yz - omega_x),  T_y = K_t (Omega_y + beta E_xz - omega_y),
//   T_z = K_a (Omega_z - omega_z),
// with Omega = curl(u)/2, E the strain rate, beta = (lambda^2 - 1) / (lambda^2 + 1) and the
// resistances of Gallily & Cohen (1979), a the equatorial semi-axis:
//   K_t = 16 pi mu a^3 lambda (1 + lambda^2) / (3 (alpha0 + lambda^2 gamma0)),
//   K_a = 32 pi mu a^3 lambda / (3 (alpha0 + beta0)), alpha0 = beta0.
// The torque-free rotation is then Jeffery's omega = Omega + beta p x (E p), whose orbits have the
// period 2 pi (lambda + 1/lambda) / shear rate. Forces come from another model (a correlation:
// drag, lift and the pressure-gradient force); its torques are replaced by these.
#include <memory>

#include "coupling/forces/hydrodynamic_model.hpp"

namespace shapeflow::coupling {

struct JefferyResistance {
  double transverse = 0, axial = 0;  // K_t, K_a
  double beta = 0;                   // (lambda^2 - 1) / (lambda^2 + 1)
};

// For a spheroid of volume-equivalent diameter d_eq and aspect ratio lambda = c / a (prolate > 1,
// oblate < 1) in a fluid of viscosity mu.
JefferyResistance jeffery_resistance(double d_eq, double aspect_ratio, double viscosity);

class JefferyLoads final : public HydrodynamicModel {
 public:
  JefferyLoads(std::shared_ptr<const HydrodynamicModel> forces, double d_eq, double aspect_ratio,
               double viscosity);
  std::string name() const override { return "jeffery"; }
  HydrodynamicLoads loads(const FluidAtParticle& fluid, const ParticleMotion& particle,
                          correlations::RangeCounters& counters) const override;
  // The torque alone, world frame.
  Vec3 torque(const FluidAtParticle& fluid, const ParticleMotion& particle) const;

 private:
  std::shared_ptr<const HydrodynamicModel> forces_;
  JefferyResistance k_;
};

}  // namespace shapeflow::coupling

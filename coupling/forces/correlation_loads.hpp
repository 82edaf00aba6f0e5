#pragma once
// The paper's hydrodynamic loads from a correlation source (a fitted table or a built-in), with
// the relative velocity u = u_f - v_p, its unit e_u, the symmetry axis a = q e_z and the flow
// frame of ibm/coefficients.hpp (e_L in the plane of u and a, e_n = e_L x e_u):
//   F_D = C_D rho/2 |u|^2 pi d^2/4 e_u                      (eq 10)
//   F_L = C_L rho/2 |u|^2 pi d^2/4 e_L                      (eq 11)
//   T_P = C_T rho/2 |u|^2 pi d^3/8 e_n                      (eq 12)
//   T_R = rho/2 (d/2)^5 |Omega| (C_R,axial Omega_axial + C_R,transverse Omega_transverse)
//                                                           (eq 13, exponent 5: see design.md)
//   Omega = curl(u_f)/2 - omega_p                           (eq 14)
//   F_P = -V_p grad p                                       (eq 2's pressure-gradient force)
// with Re = rho |u| d / mu, Re_R = rho |Omega| d^2 / mu, and the coefficients through
// correlations::RangeGuard (Stokes scaling below the range, clamped and counted above).
// Eq 2 prints the pressure term as +V_p grad P; with a hydrostatic pressure, grad p = rho_f g,
// only -V_p grad p gives Archimedes' upthrust, which is what is implemented (and tested).
// Among other particles (a voidage eps < 1 and a voidage law, correlations/voidage/) the drag is
// the law's: the correlation's C_D at the superficial slip U_s = eps u and Re_s = eps Re, times
// the law's correction f(eps, Re_s),
//   F_D = f(eps, Re_s) C_D(Re_s, phi) rho/2 |U_s|^2 pi d^2/4 e_u,
// so that a spheroid keeps its table's angle dependence; lift and torques stay the single
// particle's (no dense-suspension data exists for them).
#include <memory>

#include "correlations/correlation.hpp"
#include "correlations/voidage/voidage_law.hpp"
#include "coupling/forces/hydrodynamic_model.hpp"

namespace shapeflow::coupling {

struct PointParticleShape {
  double d_eq = 1e-3;              // volume-equivalent diameter
  Vec3 body_axis = Vec3::UnitZ();  // the symmetry axis in the body frame (design.md: z)
  double volume() const { return pi * d_eq * d_eq * d_eq / 6; }
};

class CorrelationLoads final : public HydrodynamicModel {
 public:
  // Throws InputError when `rotational_torque` is asked for and the source has no C_R.
  CorrelationLoads(std::shared_ptr<const correlations::Correlation> correlation,
                   PointParticleShape shape, FluidProperties fluid, bool rotational_torque = true,
                   std::shared_ptr<const correlations::VoidageLaw> voidage_law = nullptr);
  std::string name() const override { return "correlation"; }
  HydrodynamicLoads loads(const FluidAtParticle& fluid, const ParticleMotion& particle,
                          correlations::RangeCounters& counters) const override;

 private:
  std::shared_ptr<const correlations::Correlation> correlation_;
  correlations::RangeGuard guard_;
  PointParticleShape shape_;
  FluidProperties fluid_;
  bool rotational_torque_;
  std::shared_ptr<const correlations::VoidageLaw> voidage_law_;
};

}  // namespace shapeflow::coupling

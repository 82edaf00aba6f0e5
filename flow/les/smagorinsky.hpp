#pragma once
// Smagorinsky's model with Van Driest's wall damping (paper eqs 17 to 19):
//   nu_SGS = (C_SGS Delta (1 - exp(-y+ / A+)))^2 |S|,  Delta = (dx dy dz)^(1/3),
//   y+ = y u_tau / nu,
// y the distance to the nearest wall and u_tau that wall's friction velocity (no damping where
// there is no wall).
#include "flow/les/subgrid_model.hpp"

namespace shapeflow::flow {

class Smagorinsky final : public SubgridModel {
 public:
  explicit Smagorinsky(const SubgridSettings& settings) : settings_(settings) {}
  std::string name() const override { return "smagorinsky"; }
  void eddy_viscosity(const StaggeredGrid& grid, const VelocityView& u, double viscosity,
                      Vec eddy_viscosity) override;
  const FrictionVelocities& friction_velocities() const override { return friction_; }

 private:
  SubgridSettings settings_;
  FrictionVelocities friction_{};
};

}  // namespace shapeflow::flow

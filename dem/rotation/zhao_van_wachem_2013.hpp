#pragma once
#include "dem/rotation/rotation_integrator.hpp"

namespace shapeflow::dem {

// The paper's scheme (eqs 3 and 4; Zhao & van Wachem 2013, Acta Mech. 224:3091): a predicted
// half-step orientation from the quarter-step angular velocity, the torque taken into the body
// frame there, and the orientation advanced by the half-step angular velocity. The angular
// velocity is stored at whole steps.
class ZhaoVanWachem2013 final : public RotationIntegrator {
 public:
  std::string name() const override { return "zhao_van_wachem_2013"; }
  void advance(RotationState& s, const Vec3& inertia, const Vec3& torque, double dt) const override;
};

}  // namespace shapeflow::dem

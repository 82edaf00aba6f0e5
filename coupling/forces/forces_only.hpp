#pragma once
// Another model's forces without its torques: particles whose rotation the fluid does not drive
// (types.NAME.torque = "none").
#include <memory>

#include "coupling/forces/hydrodynamic_model.hpp"

namespace shapeflow::coupling {

class ForcesOnly final : public HydrodynamicModel {
 public:
  explicit ForcesOnly(std::shared_ptr<const HydrodynamicModel> model) : model_(std::move(model)) {}
  std::string name() const override { return model_->name() + " (forces only)"; }
  HydrodynamicLoads loads(const FluidAtParticle& fluid, const ParticleMotion& particle,
                          correlations::RangeCounters& counters) const override {
    HydrodynamicLoads l = model_->loads(fluid, particle, counters);
    l.pitching = l.rotational = Vec3::Zero();
    return l;
  }

 private:
  std::shared_ptr<const HydrodynamicModel> model_;
};

}  // namespace shapeflow::coupling

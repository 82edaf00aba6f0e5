#include "coupling/particle_loads.hpp"

#include "core/error.hpp"

namespace shapeflow::coupling {

void set_hydrodynamic_loads(dem::DemSystem& system,
                            const std::vector<const HydrodynamicModel*>& models,
                            const FluidSampler& fluid, correlations::RangeCounters& counters,
                            DragSplit* split, LoadForm form) {
  const dem::Particles& p = system.particles;
  set_hydrodynamic_loads(
      system, models, [&](std::size_t i) { return fluid(p.position[i]); }, counters, split, form);
}

void set_hydrodynamic_loads(dem::DemSystem& system,
                            const std::vector<const HydrodynamicModel*>& models,
                            const ParticleFluidSampler& fluid,
                            correlations::RangeCounters& counters, DragSplit* split,
                            LoadForm form) {
  dem::Particles& p = system.particles;
  if (models.size() != system.types().size())
    throw Error("hydrodynamic loads: one model per particle type is needed");
  if (!p.has_external_loads()) p.enable_external_loads();
  if (split) {
    split->beta.assign(p.size(), 0.0);
    split->other_force.assign(p.size(), Vec3::Zero());
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const HydrodynamicModel* model = models[std::size_t(p.type[i])];
    if (!model) {
      p.external_force[i] = p.external_torque[i] = Vec3::Zero();
      continue;
    }
    const ParticleMotion motion{p.velocity[i], system.omega_world(i), p.orientation[i]};
    const FluidAtParticle at = fluid(i);
    HydrodynamicLoads loads = model->loads(at, motion, counters);
    if (form == LoadForm::model_b) loads.drag /= at.voidage;
    p.external_force[i] = loads.force();
    p.external_torque[i] = loads.torque();
    if (split) {
      const Vec3 slip = at.velocity - p.velocity[i];
      const double slip2 = slip.squaredNorm();
      split->beta[i] = slip2 > 0 ? loads.drag.dot(slip) / slip2 : 0.0;
      split->other_force[i] = form == LoadForm::model_b ? loads.lift + loads.pressure : loads.lift;
    }
  }
}

}  // namespace shapeflow::coupling

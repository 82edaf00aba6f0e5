#pragma once
// One-way coupling's particle side: each particle's hydrodynamic force and torque, from the model
// of its type and the undisturbed fluid at its centre, put into the DEM's external loads for the
// next step. The fluid comes from a function of position: an interpolated grid field in the
// coupled solver, an analytic field in the tests and for prescribed flows.
#include <functional>
#include <vector>

#include "coupling/forces/hydrodynamic_model.hpp"
#include "dem/system.hpp"

namespace shapeflow::coupling {

using FluidSampler = std::function<FluidAtParticle(const Vec3& position)>;
// The fluid at particle i (of the DEM's particles), for what depends on more than its centre.
using ParticleFluidSampler = std::function<FluidAtParticle(std::size_t particle)>;

// What the fluid's side of two-way coupling needs of each particle's loads (same order as the
// particles): the drag as beta (u - v), beta = F_D . (u - v) / |u - v|^2 (kg/s; 0 at no slip), and
// the rest of the force: in volume-averaged flow's model A less the pressure-gradient force
// (which it leaves in the fluid's own -eps grad p), in model B all of it.
struct DragSplit {
  std::vector<double> beta;
  std::vector<Vec3> other_force;
};

// How volume-averaged flow's model B (Zhou et al. 2010, flow/navier_stokes.hpp) changes the
// loads: the drag over the voidage at the particle, f_d / eps, and in place of the
// pressure-gradient force Archimedes' upthrust -rho_f V_p g (the sampler gives grad p = rho_f g).
enum class LoadForm { model_a, model_b };

// `models[t]` for particle type t (nullptr: no fluid loads on that type).
void set_hydrodynamic_loads(dem::DemSystem& system,
                            const std::vector<const HydrodynamicModel*>& models,
                            const FluidSampler& fluid, correlations::RangeCounters& counters,
                            DragSplit* split = nullptr, LoadForm form = LoadForm::model_a);
void set_hydrodynamic_loads(dem::DemSystem& system,
                            const std::vector<const HydrodynamicModel*>& models,
                            const ParticleFluidSampler& fluid,
                            correlations::RangeCounters& counters, DragSplit* split = nullptr,
                            LoadForm form = LoadForm::model_a);

}  // namespace shapeflow::coupling

#include "coupling/point_particle_coupling.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "coupling/grid_fluid.hpp"
#include "coupling/particle_loads.hpp"

namespace shapeflow::coupling {

std::vector<std::string> coupling_mode_names() {
  return {"one-way", "two-way", "four-way"};
}

CouplingMode coupling_mode(const std::string& name) {
  if (name == "one-way") return CouplingMode::one_way;
  if (name == "two-way") return CouplingMode::two_way;
  if (name == "four-way") return CouplingMode::four_way;
  throw InputError("unknown coupling \"" + name +
                   "\"; the couplings are one-way, two-way, "
                   "four-way");
}

flow::NavierStokes::VolumeAveragedModel volume_averaged_model(const std::string& name) {
  if (name == "A") return flow::NavierStokes::VolumeAveragedModel::a;
  if (name == "B") return flow::NavierStokes::VolumeAveragedModel::b;
  throw InputError("unknown volume-averaged model \"" + name + "\"; the models are A, B");
}

bool collides(CouplingMode mode) {
  return mode == CouplingMode::four_way;
}

void CoupledFlow::add_body_forcing() {
  if (!source_) return;
  for (int c = 0; c < 3; ++c) add_acceleration(c, source_->acceleration(c));
}

void CoupledFlow::apply_implicit_forcing() {
  if (!source_) return;
  for (int c = 0; c < 3; ++c) source_->relax(c, velocity(c), settings().time_step);
}

PointParticleCoupling::PointParticleCoupling(
    CoupledFlow& flow, dem::DemSystem& dem,
    std::vector<std::shared_ptr<const HydrodynamicModel>> models, CouplingMode mode,
    InterpolationPtr scheme, double fluid_density, double load_interval)
    : flow_(flow),
      dem_(dem),
      models_(std::move(models)),
      mode_(mode),
      scheme_(std::move(scheme)),
      density_(fluid_density),
      source_(flow.grid(), fluid_density) {
  if (models_.size() != dem.types().size())
    throw Error("point-particle coupling: one hydrodynamic model per particle type is needed");
  for (const auto& m : models_) model_pointers_.push_back(m.get());
  const double ratio = flow.settings().time_step / dem.settings().time_step;
  sub_steps_ = int(std::lround(ratio));
  if (sub_steps_ < 1 || std::abs(ratio - sub_steps_) > 1e-9 * ratio)
    throw Error("point-particle coupling: the DEM's time step must divide the fluid's");
  loads_every_ =
      std::clamp(int(std::floor(load_interval / dem.settings().time_step)), 1, sub_steps_);
  if (dem.settings().particle_collisions != collides(mode))
    throw Error("point-particle coupling: the DEM's particle collisions must match the mode");
  if (mode != CouplingMode::one_way) flow.set_source(&source_);
}

void PointParticleCoupling::enable_volume_averaging(const VolumeAveraging& settings) {
  if (mode_ == CouplingMode::one_way)
    throw Error("volume-averaged coupling needs two-way or four-way coupling");
  void_fraction_ = std::make_unique<VoidFraction>(flow_.grid(), settings.kernel_half_width,
                                                  settings.minimum_voidage);
  flow_.set_volume_averaged_model(settings.model);
  load_form_ = settings.model == flow::NavierStokes::VolumeAveragedModel::b ? LoadForm::model_b
                                                                            : LoadForm::model_a;
  if (load_form_ == LoadForm::model_b && settings.pressure_force == PressureForce::kernel)
    throw InputError(
        "the kernel's pressure-gradient force is model A's: model B's particles feel Archimedes' "
        "upthrust instead");
  pressure_force_ = settings.pressure_force;
  update_void_fraction();  // the start's voidage: eps^n = eps^(n+1) on the first step
}

void PointParticleCoupling::update_void_fraction() {
  void_fraction_->clear();
  const dem::Particles& p = dem_.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    void_fraction_->add_particle(dem_.types()[std::size_t(p.type[i])], p.position[i],
                                 p.orientation[i]);
  void_fraction_->assemble();
  flow_.set_voidage(void_fraction_->voidage());
}

void PointParticleCoupling::set_loads(const GridFluid& fluid,
                                      const KernelPressureGradient* kernel_gradient) {
  if (load_form_ == LoadForm::model_b) {
    // Model B: the particles feel Archimedes' upthrust, the pressure gradient of the fluid at
    // rest under its body force (gravity), not the flow's.
    const Vec3 hydrostatic = density_ * flow_.settings().body_force;
    set_hydrodynamic_loads(
        dem_, model_pointers_,
        [&](const Vec3& x) {
          FluidAtParticle at = fluid.at(x);
          at.pressure_gradient = hydrostatic;
          return at;
        },
        counters_, &drag_split_, load_form_);
    return;
  }
  if (kernel_gradient) {
    const dem::Particles& p = dem_.particles;
    set_hydrodynamic_loads(
        dem_, model_pointers_,
        [&](std::size_t i) {
          FluidAtParticle at = fluid.at(p.position[i]);
          at.pressure_gradient = kernel_gradient->at(dem_.types()[std::size_t(p.type[i])],
                                                     p.position[i], p.orientation[i]);
          return at;
        },
        counters_, &drag_split_);
    return;
  }
  set_hydrodynamic_loads(
      dem_, model_pointers_, [&](const Vec3& x) { return fluid.at(x); }, counters_,
      void_fraction_ ? &drag_split_ : nullptr);
}

// `sub_steps` sub-steps' share of the reactions: the whole force in dilute flow; in
// volume-averaged flow the drag implicit at the particle's velocity and the rest explicit (model
// A: but the pressure-gradient force; model B: with Archimedes' upthrust).
void PointParticleCoupling::spread_reactions(int sub_steps) {
  const dem::Particles& p = dem_.particles;
  const double share = double(sub_steps) / sub_steps_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!void_fraction_) {
      source_.add_reaction(*scheme_, p.position[i], p.external_force[i] * share);
      continue;
    }
    const ComponentWeights w = scheme_->component_weights(flow_.grid(), p.position[i]);
    // Spheres have no lift: nothing to spread besides the drag.
    if (!drag_split_.other_force[i].isZero())
      source_.add_reaction(w, drag_split_.other_force[i] * share);
    source_.add_implicit_drag(w, drag_split_.beta[i] * share, p.velocity[i]);
  }
}

void PointParticleCoupling::step() {
  const double started = MPI_Wtime();
  double dem_seconds = 0;
  const bool two_way = mode_ != CouplingMode::one_way;
  {
    // The fluid at t^n (its voidage too), frozen over the step.
    const GridFluid fluid(flow_, *scheme_, density_, flow_.voidage());
    std::unique_ptr<const KernelPressureGradient> kernel_gradient;
    if (void_fraction_ && pressure_force_ == PressureForce::kernel)  // model A's alone
      kernel_gradient = std::make_unique<const KernelPressureGradient>(
          flow_.grid(), flow_.pressure_field(), density_, *void_fraction_);
    if (two_way) source_.clear();
    for (int s = 0; s < sub_steps_; ++s) {
      if (s % loads_every_ == 0) {
        set_loads(fluid, kernel_gradient.get());
        // Volume-averaged: the held loads' reactions at once, at the positions where they were
        // evaluated (the drag's split is per particle in this order, which a migration changes);
        // dilute flow spreads each sub-step's at the particles' place then.
        if (two_way && void_fraction_) spread_reactions(std::min(loads_every_, sub_steps_ - s));
      }
      if (two_way && !void_fraction_) spread_reactions(1);
      if (hold_particles_) continue;
      const double dem_started = MPI_Wtime();
      dem_.step();
      dem_seconds += MPI_Wtime() - dem_started;
    }
  }
  if (void_fraction_ && !hold_particles_) update_void_fraction();
  if (two_way) source_.assemble(flow_.voidage());
  const double fluid_started = MPI_Wtime();
  timings_.dem += dem_seconds;
  timings_.coupling += fluid_started - started - dem_seconds;
  flow_.step();
  timings_.fluid += MPI_Wtime() - fluid_started;
}

}  // namespace shapeflow::coupling

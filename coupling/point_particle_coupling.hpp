#pragma once
// The Euler-Lagrange time loop of point particles in a resolved flow (the paper's section 5), one
// fluid step at a time:
//   1. the fluid at t^n (interpolated to the particles, coupling/grid_fluid.hpp) stays frozen
//      over the step; the DEM takes its sub-steps (as short as its contacts need), the loads
//      re-evaluated at the particles' current position and motion every `load_interval` (the
//      drag is explicit: a quarter of the Stokes time resolves it) and held in between;
//   2. two-way and four-way: the reactions, averaged over the sub-steps, are spread to the grid
//      (coupling/momentum_source.hpp) as the source of the fluid's step;
//   3. the fluid steps from t^n to t^(n+1).
// One-way: the particles feel the fluid, not the other way round, and pass through each other;
// two-way adds the reaction; four-way adds the particle-particle collisions of the DEM (walls
// collide in every mode).
// Volume-averaged CFD/DEM (issue 8, enable_volume_averaging): before the fluid's step the void
// fraction of the particles' new positions (coupling/void_fraction.hpp) goes to the flow
// solver's continuity (flow/navier_stokes.hpp, set_voidage); the particles see the voidage of the
// step's start around them (their drag law's eps); the fluid feels each drag semi-implicitly (its
// beta (u - v) relaxed at the end of the predictor, stable at any fluid time step) and the rest
// of the force but the pressure-gradient force explicitly, over eps V (model A of Zhou et al.
// 2010: the fluid's own -eps grad p carries the pressure's share); or, in model B, the drag over
// eps and Archimedes' upthrust in place of the pressure-gradient force, the upthrust returned to
// the fluid too (its -grad p undivided).
#include <memory>
#include <string>
#include <vector>

#include "coupling/forces/hydrodynamic_model.hpp"
#include "coupling/interpolation/interpolation.hpp"
#include "coupling/kernel_pressure_gradient.hpp"
#include "coupling/momentum_source.hpp"
#include "coupling/particle_loads.hpp"
#include "coupling/void_fraction.hpp"
#include "dem/system.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::coupling {

enum class CouplingMode { one_way, two_way, four_way };
CouplingMode coupling_mode(const std::string& name);  // "one-way", "two-way", "four-way"
std::vector<std::string> coupling_mode_names();
bool collides(CouplingMode mode);  // particle-particle collisions

// The flow solver with the particles' momentum source in its predictor.
class CoupledFlow final : public flow::NavierStokes {
 public:
  using NavierStokes::NavierStokes;
  void set_source(const MomentumSource* source) { source_ = source; }

 protected:
  void add_body_forcing() override;
  void apply_implicit_forcing() override;

 private:
  const MomentumSource* source_ = nullptr;
};

struct VolumeAveraging {
  double kernel_half_width = 0;  // b of the void fraction's kernel, m
  double minimum_voidage = 0.2;
  // Zhou et al. 2010's model A or B (flow/navier_stokes.hpp, coupling/particle_loads.hpp).
  flow::NavierStokes::VolumeAveragedModel model = flow::NavierStokes::VolumeAveragedModel::a;
  // Model A's pressure-gradient force: interpolated at the particles' centres, or through the
  // void fraction's kernel, conservative to rounding (coupling/kernel_pressure_gradient.hpp).
  PressureForce pressure_force = PressureForce::interpolated;
};
// "A" or "B"
flow::NavierStokes::VolumeAveragedModel volume_averaged_model(const std::string& name);

struct CouplingTimings {  // wall-clock seconds on this rank, summed over the steps
  double fluid = 0, coupling = 0, dem = 0;
};

class PointParticleCoupling {
 public:
  // `models[t]` for particle type t (nullptr: no fluid loads on that type). The DEM's time step
  // must divide the fluid's.
  PointParticleCoupling(CoupledFlow& flow, dem::DemSystem& dem,
                        std::vector<std::shared_ptr<const HydrodynamicModel>> models,
                        CouplingMode mode, InterpolationPtr scheme, double fluid_density,
                        double load_interval);
  // Volume-averaged flow from the next step on (two-way and four-way only). The reactions of the
  // loads held over `load_interval` are spread at once, where the loads were evaluated.
  // Collective.
  void enable_volume_averaging(const VolumeAveraging& settings);
  // A fixed bed: the particles feel the fluid but hold their place (the DEM does not step).
  void hold_particles(bool hold) { hold_particles_ = hold; }
  // One fluid step (with its DEM sub-steps). Collective.
  void step();
  // The void fraction from the particles' present positions, handed to the flow (set_voidage):
  // after the particles were replaced (a restart). Collective.
  void update_void_fraction();
  // The void fraction of the particles' positions (nullptr unless volume-averaged).
  const VoidFraction* void_fraction() const { return void_fraction_.get(); }

  int sub_steps() const { return sub_steps_; }
  int sub_steps_per_load() const { return loads_every_; }
  CouplingMode mode() const { return mode_; }
  const Interpolation& interpolation() const { return *scheme_; }
  // Evaluations of the correlations outside their range, on this rank.
  const correlations::RangeCounters& range_counters() const { return counters_; }
  const CouplingTimings& timings() const { return timings_; }

 private:
  // `kernel_gradient`: model A's conservative pressure-gradient force, or nullptr.
  void set_loads(const class GridFluid& fluid, const KernelPressureGradient* kernel_gradient);
  void spread_reactions(int sub_steps);

  CoupledFlow& flow_;
  dem::DemSystem& dem_;
  std::vector<std::shared_ptr<const HydrodynamicModel>> models_;
  std::vector<const HydrodynamicModel*> model_pointers_;
  CouplingMode mode_;
  InterpolationPtr scheme_;
  double density_;
  int sub_steps_ = 1, loads_every_ = 1;
  MomentumSource source_;
  std::unique_ptr<VoidFraction> void_fraction_;
  DragSplit drag_split_;
  LoadForm load_form_ = LoadForm::model_a;
  PressureForce pressure_force_ = PressureForce::interpolated;
  bool hold_particles_ = false;
  correlations::RangeCounters counters_;
  CouplingTimings timings_;
};

}  // namespace shapeflow::coupling

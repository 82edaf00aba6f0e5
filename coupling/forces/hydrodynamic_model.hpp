#pragma once
// The fluid's force and torque on a point particle from the undisturbed fluid at its centre (the
// interpolated velocity, vorticity and pressure gradient) and its motion, one model per class,
// chosen by name: the correlation model of the paper's eqs 10 to 14 and eq 2's pressure-gradient
// force (coupling/forces/correlation_loads.hpp), Jeffery's resistance for spheroids in the Stokes
// regime (coupling/forces/jeffery_loads.hpp).
#include <string>

#include "core/math.hpp"
#include "correlations/range_guard.hpp"

namespace shapeflow::coupling {

struct FluidProperties {
  double density = 1.2;       // kg/m^3
  double viscosity = 1.8e-5;  // Pa s (dynamic)
};

// The undisturbed fluid at the particle's centre, world frame.
struct FluidAtParticle {
  Vec3 velocity = Vec3::Zero();
  Vec3 vorticity = Vec3::Zero();  // curl u
  Vec3 pressure_gradient = Vec3::Zero();
  // Velocity gradient G_ij = du_i/dx_j (Jeffery's model needs the strain rate as well).
  Mat3 velocity_gradient = Mat3::Zero();
  // The fluid's volume fraction around the particle (volume-averaged CFD/DEM); 1: alone.
  double voidage = 1;
};

struct ParticleMotion {
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();  // world frame
  Quat orientation = Quat::Identity();   // body to world
};

struct HydrodynamicLoads {
  Vec3 drag = Vec3::Zero(), lift = Vec3::Zero(), pressure = Vec3::Zero();
  Vec3 pitching = Vec3::Zero(), rotational = Vec3::Zero();  // torques about the centre
  double re = 0, phi = 0, re_r = 0;                         // phi in radians, folded into [0, pi/2]
  Vec3 force() const { return drag + lift + pressure; }
  Vec3 torque() const { return pitching + rotational; }
};

class HydrodynamicModel {
 public:
  virtual ~HydrodynamicModel() = default;
  virtual std::string name() const = 0;
  // `counters` counts the evaluations below and above the correlation's range.
  virtual HydrodynamicLoads loads(const FluidAtParticle& fluid, const ParticleMotion& particle,
                                  correlations::RangeCounters& counters) const = 0;
};

}  // namespace shapeflow::coupling

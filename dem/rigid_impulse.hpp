#pragma once
// An instantaneous impulse J n at a point of a rigid body, `arm` from its centre of mass: the
// common step of the hard (impulsive) contacts with walls (dem/hard_wall.hpp) and between
// particles (dem/hard_collision.hpp). Frictionless: the impulse is along the contact normal.
#include "core/math.hpp"
#include "dem/particle_type.hpp"

namespace shapeflow::dem {

// The point's velocity change along n per unit impulse along n:
//   1/m + n . ((I^-1 (arm x n)) x arm),
// with the inertia turned into the world frame by the orientation q.
double inverse_mass_along(const ParticleType& type, const Quat& q, const Vec3& arm, const Vec3& n);

// Adds the impulse `impulse` (world frame, at `arm`) to the velocity and to the angular velocity
// as the particle stores it (world frame for spheres, body frame otherwise).
void apply_impulse(const ParticleType& type, const Quat& q, const Vec3& arm, const Vec3& impulse,
                   Vec3& velocity, Vec3& omega_body);

// Newton's law of restitution at the contact point: the impulse that turns the approach speed
// along n (negative) into -e times it, for the summed inverse masses along n of the bodies.
inline double restitution_impulse(double approach, double restitution, double inverse_masses) {
  return -(1 + restitution) * approach / inverse_masses;
}

}  // namespace shapeflow::dem

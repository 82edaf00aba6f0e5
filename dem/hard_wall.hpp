#pragma once
// Hard walls: an instantaneous, frictionless rebound instead of a soft contact, as the
// point-particle literature treats walls (Marchioli et al. 2008: elastic rebound). After a step,
// a particle whose deepest sub-sphere overlaps a wall and approaches it receives the impulse
//   J = -(1 + e) v_n / (1/m + n . ((I^-1 (r x n)) x r)),
// at the sub-sphere's contact point r (from the centre of mass), v_n the normal velocity of that
// point relative to the wall, e the pair's restitution; and is moved out along the normal. With
// e = 1 it conserves the kinetic energy, translational and rotational together. No time step
// resolves a contact: a coupled run sub-steps for its particles' Stokes time only.
#include "core/math.hpp"
#include "dem/particle_type.hpp"
#include "dem/wall.hpp"

namespace shapeflow::dem {

struct RigidState {
  Vec3& position;
  Vec3& velocity;
  Quat& orientation;
  Vec3& omega_body;  // world frame for spheres (ParticleType::is_sphere)
};

// Returns whether the particle rebounded.
bool rebound_from(const Wall& wall, const ParticleType& type, double restitution, RigidState s);

}  // namespace shapeflow::dem

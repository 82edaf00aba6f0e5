#pragma once
// Hard collisions between particles: instantaneous, frictionless impulses instead of soft
// contacts, for dilute point-particle runs (four-way coupling in a channel), where a time step
// that resolves a Hertz contact of micrometre particles would be thousands of times the Stokes
// time's. The detection looks ahead: over the coming step every sub-sphere moves on a straight
// line at the velocity of its centre, v + omega x arm, and a pair collides at the earliest root in
// [0, dt) of |d + w t| = r_a + r_b (d, w: relative position and velocity), so that particles that
// travel many diameters a step (a DEM sub-step at the Stokes time) do not pass through each other.
// Of the sub-sphere pairs of two particles the earliest contact acts; the impulse is
//   J = -(1 + e) v_n / (1/m_i + 1/m_j + n.((I_i^-1 (r_i x n)) x r_i) + n.((I_j^-1 (r_j x n)) x
//   r_j)),
// v_n the approach speed of the contact points along the normal n (dem/rigid_impulse.hpp), r the
// arms to the contact point at the time of contact. It is applied at the start of the step, with
// the position moved back by t times the velocity change: the step's integration then gives the
// path of an event-driven collision (old velocity until t, new after), which keeps the angular
// momentum about any point (the orientation is not corrected: its change over t is ignored).
// All impulses of a step come from the velocities before any of them (a Jacobi sweep): each rank
// computes a pair with a ghost from the same data as the ghost's rank, so that the result does not
// depend on the number of ranks. With e = 1 a binary collision conserves the kinetic energy;
// every collision conserves linear and angular momentum.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/math.hpp"
#include "dem/domain.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particle_type.hpp"
#include "dem/particles.hpp"

namespace shapeflow::dem {

// The earliest time in [0, dt) at which two spheres at relative position d, moving at relative
// velocity w, touch (`reach`: the sum of their radii); 0 if they overlap and approach already;
// infinity if they do not touch within the step.
double time_to_contact(const Vec3& d, const Vec3& w, double reach, double dt);

class HardCollisions {
 public:
  struct Step {
    const SubSpheres& subs;
    Particles& particles;  // this rank's particles, then its ghosts
    std::size_t locals;    // particles before the ghosts
    const Vec3* omega_world;
    const std::vector<ParticleType>& types;
    std::function<double(int, int)> restitution;  // by particle types
    const Domain* periodic;                       // minimum images (null: no periodic direction)
    double dt;
  };
  // Applies this step's collisions to this rank's particles; returns the collisions, a collision
  // with a ghost counting one half (its other half is on the ghost's rank).
  double resolve(const Step& step, const std::vector<NeighbourPair>& pairs);
  double total() const { return total_; }               // collisions so far, this rank's share
  void restore_total(double total) { total_ = total; }  // after a restart

 private:
  struct Candidate {
    std::int64_t first_id, second_id;    // the smaller particle id first: the same on every rank
    std::int64_t first_key, second_key;  // their sub-spheres (SubSpheres::key)
    double time;
    int i, j;  // particles; n points from j to i at the contact
    Vec3 normal, arm_i, arm_j;
  };
  std::vector<Candidate> candidates_;
  std::vector<double> impulses_;
  double total_ = 0;
};

}  // namespace shapeflow::dem

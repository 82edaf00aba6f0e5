#pragma once
// The DEM: particle types, particles, walls and the contact laws, advanced in time by
//   compute_forces()  gravity, external forces, sub-sphere contacts and wall contacts at step n;
//   integrate()       translation by symplectic Euler, rotation by the chosen quaternion scheme.
// Distributed over MPI ranks (distribute()), `particles` holds this rank's particles; the
// neighbours' particles near its box come in as ghosts inside step() (dem/particle_exchange.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact/normal_model.hpp"
#include "dem/contact/pair_properties.hpp"
#include "dem/decomposition.hpp"
#include "dem/domain.hpp"
#include "dem/hard_collision.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particle_exchange.hpp"
#include "dem/particle_type.hpp"
#include "dem/particles.hpp"
#include "dem/rotation/rotation_integrator.hpp"
#include "dem/wall.hpp"

namespace shapeflow::dem {

struct DemSettings {
  double time_step = 1e-5;
  Vec3 gravity = Vec3::Zero();
  double skin = 0;  // 0: a quarter of the smallest particle's volume-equivalent radius
  double max_overlap_fraction = 0.5;  // of the smaller radius: beyond it the run stops
  // Contacts between particles (off: only walls; point-particle runs in one- and two-way
  // coupling, where particles pass through each other).
  bool particle_collisions = true;
  // Walls as instantaneous frictionless rebounds (dem/hard_wall.hpp) instead of soft contacts.
  bool hard_walls = false;
  // Collisions between particles as instantaneous frictionless impulses detected ahead over the
  // step (dem/hard_collision.hpp) instead of soft contacts.
  bool hard_particle_collisions = false;
};

struct Energies {  // over all ranks
  double translational = 0, rotational = 0, elastic = 0, potential = 0;
  long particles = 0, contacts = 0;
  Vec3 momentum = Vec3::Zero();
  Vec3 angular_momentum = Vec3::Zero();  // about the origin
  double total() const { return translational + rotational + elastic + potential; }
};

class DemSystem {
 public:
  DemSystem(std::vector<ParticleType> types, std::vector<Material> materials,
            std::vector<Wall> walls, const Domain& domain, NormalModelPtr normal,
            RotationIntegratorPtr rotation, const DemSettings& settings);

  Particles particles;

  // Spreads the particles over the ranks of `decomposition`: from then on each rank keeps the
  // particles it owns. Call before initialise(), with every rank holding every particle (as the
  // placement and a checkpoint give them). Throws where a rank's box is narrower than halo().
  void distribute(const Decomposition& decomposition);
  // Every rank holds every particle again (a restart): keeps those this rank owns.
  void keep_owned();
  const Decomposition& decomposition() const { return decomposition_; }
  // How far from its box a rank needs the other ranks' particles: twice the largest bounding
  // radius plus the skin.
  double halo() const;
  std::size_t ghosts() const { return exchange_ ? exchange_->ghosts() : 0; }
  // Point-to-point messages this rank sent, and their bytes, since the start.
  long messages_sent() const { return exchange_ ? exchange_->messages() : 0; }
  long bytes_sent() const { return exchange_ ? exchange_->bytes() : 0; }
  // Seconds spent in messages between ranks (ghosts, migration and the rebuild vote).
  double communication_seconds() const;

  // Call once after adding particles: converts the initial angular velocities to what the
  // rotation scheme stores.
  void initialise();
  // Before initialise() (the rotation schemes start from a half step of this size).
  void set_time_step(double dt) { settings_.time_step = dt; }
  void step();

  Energies energies() const;  // collective
  // The momentum each wall has given the particles since the last call (or the start, or the
  // restart): the time integral of its contact forces plus its hard rebounds' impulses, by wall as
  // in walls(); starts the next interval from zero. Over the interval's length, the wall's mean
  // force on the particles. Collective.
  std::vector<Vec3> take_wall_impulses();
  // The particle with the largest kinetic energy over all ranks (where an instability shows
  // first). Collective.
  struct Located {
    std::int64_t id = -1;
    Vec3 position = Vec3::Zero();
  };
  Located most_energetic_particle() const;
  // False where something does work on the particles: moving walls, external forces, gravity
  // along a periodic direction.
  bool conserves_energy() const;

  // Everything beyond the particles that a restart needs to continue bit-for-bit. Taking it also
  // makes the next step rebuild the neighbour list, as the restarted run will.
  struct State {
    double time = 0;
    long steps = 0;
    std::vector<Vec3> wall_points;
    std::vector<KeyedWallHistory> wall_history;
    std::vector<NeighbourList::KeyedHistory> pair_history;
    double hard_collisions = 0;       // the run's, over all ranks (a restart gives them to rank 0)
    std::vector<Vec3> wall_impulses;  // not yet taken (take_wall_impulses), the same
  };
  State checkpoint();  // collective
  void restore(const State& state);
  double time() const { return time_; }
  long step_count() const { return steps_; }
  long contacts() const { return contact_halves_ / 2; }  // touching this rank's particles
  // Hard collisions so far with this rank's particles (one with a ghost counts one half).
  double hard_collisions() const { return hard_.total(); }
  const std::vector<ParticleType>& types() const { return types_; }
  const std::vector<Wall>& walls() const { return walls_; }
  std::vector<Wall>& walls() { return walls_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  const PairProperties& pair(int material_a, int material_b) const {
    return pairs_[material_a * materials_.size() + material_b];
  }
  const NormalModel& normal_model() const { return *normal_; }
  const RotationIntegrator& rotation() const { return *rotation_; }
  const DemSettings& settings() const { return settings_; }
  Vec3 omega_world(std::size_t p) const;

  // Steps that resolve the shortest contact of any type pair (and type-wall pair) at impact speed
  // `speed`, and the Rayleigh time of the smallest sub-sphere: the time-step check's figures.
  double steps_per_contact(double speed) const;
  double steps_per_rayleigh_time() const;

 private:
  void refresh_particles();
  void sort_particles();
  void rebuild();
  std::vector<KeyedWallHistory> keyed_wall_histories() const;
  void apply_wall_histories(const std::vector<KeyedWallHistory>& histories);
  bool any_rank(bool flag);
  std::vector<Vec3> wall_impulses_over_ranks() const;  // collective
  void compute_forces();
  void integrate();
  struct Tally {  // summed in registers over the contact loop
    double elastic = 0;
    long contacts = 0;
  };
  template <class Law, bool SpheresOnly, bool WithGhosts>
  void contact(const Law& law, NeighbourPair& pair, Tally& tally);
  [[noreturn]] void overlap_too_large(int a, int b, double overlap) const;
  bool walls_moved() const;
  void rebuild_wall_list();
  template <class Law>
  void wall_contacts(const Law& law, Tally& tally);
  // Returns the force the wall applied (zero out of contact).
  template <class Law>
  Vec3 wall_contact(const Law& law, int a, const Wall& wall, ContactHistory& history,
                    std::uint8_t& active, Tally& tally);
  void apply(int p, const Vec3& force, const Vec3& arm);
  bool hard_particles() const {
    return settings_.particle_collisions && settings_.hard_particle_collisions;
  }
  bool soft_particles() const {
    return settings_.particle_collisions && !settings_.hard_particle_collisions;
  }
  double reach_this_step() const;
  void resolve_hard_collisions();

  std::vector<ParticleType> types_;
  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_;       // [material * materials + material]
  std::vector<PairProperties> type_pairs_;  // [type * types + type]
  std::vector<Wall> walls_;
  Domain domain_;
  NormalModelPtr normal_;
  RotationIntegratorPtr rotation_;
  DemSettings settings_;
  Decomposition decomposition_;
  std::unique_ptr<ParticleExchange> exchange_;  // none on one rank
  bool ghosts_current_ = false;  // the ghosts of the last rebuild are still the ones to update
  double vote_seconds_ = 0;      // in the rebuild vote
  std::size_t local_subs_ = 0;   // sub-spheres of this rank's particles (the ghosts' follow)
  std::vector<KeyedWallHistory> restored_wall_history_;
  SubSpheres subs_;
  NeighbourList neighbours_;
  std::vector<ContactHistory> wall_history_;  // [sub-sphere * walls + wall]
  std::vector<std::uint8_t> wall_active_;     // the same, 1 byte each: most walls are far
  std::vector<Vec3> omega_world_;
  const Vec3* omega_ = nullptr;       // world-frame angular velocities for the contacts
  double largest_displacement2_ = 0;  // of a sub-sphere since the neighbour list was built
  bool any_periodic_ = false;
  std::vector<Vec3> type_lower_limit_, type_upper_limit_;  // where a particle has left the box
  long sort_count_ = 0;                                    // reorderings of the particles so far
  long subs_order_ = -1;  // the reordering the sub-spheres' owners and keys are for
  std::size_t subs_particles_ = 0;
  struct NearWall {
    int sub, wall;
  };
  std::vector<NearWall> near_wall_;   // built with the neighbour list
  std::vector<Vec3> wall_reference_;  // the walls' points when it was built
  HardCollisions hard_;
  std::vector<Vec3> wall_impulse_;  // [wall], given to this rank's particles
  double elastic_ = 0;
  double time_ = 0;
  long steps_ = 0;
  long contact_halves_ = 0;  // a contact with a ghost is half this rank's
};

}  // namespace shapeflow::dem

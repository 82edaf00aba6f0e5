#pragma once
// The particles' traffic between ranks, staged axis by axis as in LAMMPS (a ghost received along x
// is passed on along y and z, so edge and corner neighbours need no messages of their own):
//   migrate()       each particle to the rank that owns its centre, with its contact histories;
//   build_ghosts()  copies of the other ranks' particles within the halo of this rank's box
//                   (periodic images shifted), remembered as send lists;
//   append_ghosts() the same ghosts again, with their owners' current state, every step.
// A contact between a particle and a ghost is computed on both ranks, each keeping the force on
// its own particle; the pair's sub-spheres are ordered by key, so both ranks do the same sums.
#include <cstdint>
#include <utility>
#include <vector>

#include "dem/decomposition.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"

namespace shapeflow::dem {

// A wall contact's history by the stable key of its sub-sphere (particle id * 1024 + index).
struct KeyedWallHistory {
  std::int64_t sub;
  int wall;
  ContactHistory history;
};

// The particle a sub-sphere key belongs to.
inline std::int64_t owner_id(std::int64_t sub_key) {
  return sub_key / 1024;
}

class ParticleExchange {
 public:
  explicit ParticleExchange(Decomposition decomposition) : d_(std::move(decomposition)) {}

  // `p` holds this rank's particles only. Pair histories are kept here as well as sent with a
  // migrating particle (the other particle of the pair may stay); wall histories go with theirs.
  void migrate(Particles& p, std::vector<NeighbourList::KeyedHistory>& pairs,
               std::vector<KeyedWallHistory>& walls);
  // Appends the ghosts to `p` (this rank's particles only) and records the send lists.
  void build_ghosts(Particles& p, double halo);
  // Appends the ghosts of the last build to `p` (this rank's particles only), as they are now.
  void append_ghosts(Particles& p);
  std::size_t ghosts() const { return ghosts_; }
  // Seconds spent in this class's messages (including waiting for the other ranks).
  double seconds() const { return seconds_; }
  long messages() const { return messages_; }
  long bytes() const { return bytes_; }

 private:
  struct Stage {
    int to = -1, from = -1;  // ranks (MPI_PROC_NULL where there is none)
    int axis = 0;
    int tag = 0;       // the same stage has the same tag on every rank
    double shift = 0;  // added to the position along axis
    std::vector<int> send;
    int receive = 0;
  };
  template <class T>
  std::vector<T> sendrecv(const std::vector<T>& out, int to, int from, int tag, long expected = -1);

  Decomposition d_;
  std::vector<std::int64_t> ghost_id_;  // of the last build, in the order they are appended
  std::vector<int> ghost_type_;
  std::vector<Stage> stages_;
  std::size_t ghosts_ = 0;
  double seconds_ = 0;
  long messages_ = 0, bytes_ = 0;
};

}  // namespace shapeflow::dem

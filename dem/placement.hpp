#pragma once
// Initial placement of the particles of each type, as the case asks ([types.NAME] placement):
// random sequential insertion without overlap, a cubic lattice, or positions from a CSV file.
// Bounding spheres keep particles of all types apart.
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/input/case_file.hpp"
#include "dem/domain.hpp"
#include "dem/particle_type.hpp"
#include "dem/particles.hpp"

namespace shapeflow::dem {

// A uniformly distributed random rotation (Shoemake 1992).
Quat random_orientation(std::mt19937_64& random);

class Placement {
 public:
  Placement(const std::vector<ParticleType>& types, std::uint64_t seed);
  // Places type `type` by the keys under `prefix` ("types.beads."); returns the largest initial
  // speed given. Input errors name the key.
  double place(const Case& c, const std::string& prefix, int type, const Domain& domain,
               Particles& particles);

 private:
  struct Placed {
    Vec3 x;
    double r;
  };
  std::array<long, 3> cell(const Vec3& x) const;
  bool free_at(const Vec3& x, double r) const;
  void add(Particles& particles, int type, const Vec3& x, const Vec3& v, bool aligned, double r);

  const std::vector<ParticleType>& types_;
  std::mt19937_64 random_;
  double cell_size_ = 1;
  std::vector<Placed> placed_;
  std::map<std::array<long, 3>, std::vector<int>> cells_;  // placed particles by cell
  std::int64_t next_id_ = 0;
};

}  // namespace shapeflow::dem

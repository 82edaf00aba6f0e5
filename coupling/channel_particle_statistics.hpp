#pragma once
// Statistics of the particles in a channel, binned by the distance to the nearer wall (both
// halves folded together, bins the wall-normal cells of the fluid grid) and averaged over the
// samples: the number concentration over its mean (Marchioli et al. 2008's C/C_0), the mean and
// rms particle velocities and, for elongated particles, the mean |direction cosine| of the
// symmetry axis with x (the stream), y (the wall normal) and z (1/2 for random orientations).
#include <array>
#include <filesystem>
#include <vector>

#include "dem/system.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow {
class Hdf5Writer;
}

namespace shapeflow::coupling {

struct ParticleProfile {
  std::vector<double> wall_distance;  // bin centres
  std::vector<double> concentration;  // over the mean over the channel
  std::vector<Vec3> velocity, rms;
  std::vector<Vec3> direction_cosine;  // mean |a . e_x|, |a . e_y|, |a . e_z|
  std::vector<double> count;           // particles per sample in the bin
};

class ChannelParticleStatistics {
 public:
  // `body_axis`: the symmetry axis in the body frame (design.md: z).
  explicit ChannelParticleStatistics(const flow::StaggeredGrid& grid,
                                     Vec3 body_axis = Vec3::UnitZ());
  // One sample of this rank's particles. Collective.
  void accumulate(const dem::DemSystem& system);
  long samples() const { return samples_; }
  ParticleProfile profile() const;
  // A CSV by rank 0 (under a temporary name): wall distance, y+, C/C0, mean and rms velocities
  // in m/s and in wall units, direction cosines, particles per sample. Collective.
  void write_csv(const std::filesystem::path& path, double viscosity,
                 double friction_velocity) const;
  void write_state(Hdf5Writer& h5) const;
  void read_state(const std::filesystem::path& file);

 private:
  static constexpr int columns = 10;  // count, u, v, w, uu, vv, ww, |ax|, |ay|, |az|
  int bin_of(double y) const;
  const flow::StaggeredGrid& grid_;
  Vec3 body_axis_;
  std::vector<double> edges_;  // wall distances, from 0 to h
  std::vector<std::array<double, columns>> sums_;
  long samples_ = 0;
};

}  // namespace shapeflow::coupling

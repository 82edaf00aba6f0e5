#pragma once
// Statistics of a channel flow (homogeneous along x and z): averages over the x-z planes of cell
// centres and over time, as functions of y: the mean velocity, the Reynolds stresses
// <u'u'>, <v'v'>, <w'w'>, <u'v'> (about the mean over planes and samples together) and, with the
// friction velocity, the same in wall units. Each velocity component is taken to the cell centres
// by the mean of its two faces.
#include <filesystem>
#include <vector>

#include "flow/navier_stokes.hpp"

namespace shapeflow {
class Hdf5Writer;
}

namespace shapeflow::flow {

struct ChannelProfile {
  std::vector<double> y;               // cell centres
  std::vector<double> u, v, w;         // means
  std::vector<double> uu, vv, ww, uv;  // Reynolds stresses
};

class ChannelStatistics {
 public:
  explicit ChannelStatistics(const StaggeredGrid& grid);
  // One sample of the current fields. Collective.
  void accumulate(const NavierStokes& flow);
  long samples() const { return samples_; }
  // The averages so far (the same on every rank).
  ChannelProfile profile() const;
  // y, y+ (from the nearer wall), the means and stresses and, in wall units, U+ and the rms
  // u'+, v'+, w'+ and -<u'v'>+: a CSV written by rank 0 under a temporary name. Collective.
  void write_csv(const std::filesystem::path& path, double viscosity,
                 double friction_velocity) const;
  // The sums so far in a checkpoint (/channel_statistics), and back. Collective; read_state
  // throws when the file's rows are not this grid's.
  void write_state(Hdf5Writer& h5) const;
  void read_state(const std::filesystem::path& file);

 private:
  const StaggeredGrid& grid_;
  long samples_ = 0;
  // Per cell row j: sums of area-weighted u, v, w, uu, vv, ww, uv over samples, and the area.
  std::vector<std::array<double, 7>> sums_;
  double plane_area_ = 0;
};

}  // namespace shapeflow::flow

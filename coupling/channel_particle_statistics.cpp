#include "coupling/channel_particle_statistics.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_file.hpp"

namespace shapeflow::coupling {

ChannelParticleStatistics::ChannelParticleStatistics(const flow::StaggeredGrid& grid,
                                                     Vec3 body_axis)
    : grid_(grid), body_axis_(body_axis.normalized()) {
  if (!grid.periodic(0) || !grid.periodic(2) || grid.periodic(1))
    throw Error("channel particle statistics need x and z periodic and y bounded");
  const flow::Axis& y = grid.axis(1);
  const double half = 0.5 * y.length();
  for (int i = 0; i <= y.cells() && y.face(i) - y.lower() < half * (1 - 1e-12); ++i)
    edges_.push_back(y.face(i) - y.lower());
  edges_.push_back(half);
  sums_.assign(edges_.size() - 1, std::array<double, columns>{});
}

int ChannelParticleStatistics::bin_of(double y) const {
  const flow::Axis& axis = grid_.axis(1);
  const double wall = std::clamp(std::min(y - axis.lower(), axis.upper() - y), 0.0, edges_.back());
  const auto it = std::upper_bound(edges_.begin(), edges_.end(), wall);
  return std::clamp(int(it - edges_.begin()) - 1, 0, int(sums_.size()) - 1);
}

void ChannelParticleStatistics::accumulate(const dem::DemSystem& system) {
  std::vector<std::array<double, columns>> sample(sums_.size(), std::array<double, columns>{});
  const dem::Particles& p = system.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto& s = sample[std::size_t(bin_of(p.position[i].y()))];
    const Vec3& v = p.velocity[i];
    const Vec3 axis = p.orientation[i] * body_axis_;
    const double row[columns] = {1,
                                 v.x(),
                                 v.y(),
                                 v.z(),
                                 v.x() * v.x(),
                                 v.y() * v.y(),
                                 v.z() * v.z(),
                                 std::abs(axis.x()),
                                 std::abs(axis.y()),
                                 std::abs(axis.z())};
    for (int q = 0; q < columns; ++q) s[std::size_t(q)] += row[q];
  }
  MPI_Allreduce(MPI_IN_PLACE, sample.data()->data(), int(columns * sample.size()), MPI_DOUBLE,
                MPI_SUM, grid_.comm());
  for (std::size_t b = 0; b < sums_.size(); ++b)
    for (std::size_t q = 0; q < columns; ++q) sums_[b][q] += sample[b][q];
  ++samples_;
}

ParticleProfile ChannelParticleStatistics::profile() const {
  ParticleProfile out;
  double total = 0;
  for (const auto& s : sums_) total += s[0];
  const double half = edges_.back();
  for (std::size_t b = 0; b < sums_.size(); ++b) {
    const auto& s = sums_[b];
    const double n = s[0];
    out.wall_distance.push_back(0.5 * (edges_[b] + edges_[b + 1]));
    // Particles in the bin over those the bin would hold at the mean concentration.
    const double share = (edges_[b + 1] - edges_[b]) / half;
    out.concentration.push_back(total > 0 ? n / (total * share) : 0.0);
    out.count.push_back(samples_ > 0 ? n / double(samples_) : 0.0);
    Vec3 mean = Vec3::Zero(), rms = Vec3::Zero(), cosine = Vec3::Zero();
    if (n > 0)
      for (int d = 0; d < 3; ++d) {
        mean(d) = s[std::size_t(1 + d)] / n;
        rms(d) = std::sqrt(std::max(0.0, s[std::size_t(4 + d)] / n - mean(d) * mean(d)));
        cosine(d) = s[std::size_t(7 + d)] / n;
      }
    out.velocity.push_back(mean);
    out.rms.push_back(rms);
    out.direction_cosine.push_back(cosine);
  }
  return out;
}

void ChannelParticleStatistics::write_csv(const std::filesystem::path& path, double nu,
                                          double u_tau) const {
  const ParticleProfile p = profile();
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  if (rank != 0) return;
  std::ofstream out(partial_path(path));
  if (!out) throw Error("could not write " + partial_path(path).string());
  out << "wall_distance,y_plus,concentration,u,v,w,u_rms,v_rms,w_rms,u_plus,u_rms_plus,"
         "v_rms_plus,w_rms_plus,cos_x,cos_y,cos_z,particles\n";
  const double t = u_tau > 0 ? u_tau : 1.0;
  for (std::size_t b = 0; b < p.wall_distance.size(); ++b) {
    const Vec3 &u = p.velocity[b], &r = p.rms[b], &a = p.direction_cosine[b];
    out << fmt::format(
        "{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
        "{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
        p.wall_distance[b], p.wall_distance[b] * u_tau / nu, p.concentration[b], u.x(), u.y(),
        u.z(), r.x(), r.y(), r.z(), u.x() / t, r.x() / t, r.y() / t, r.z() / t, a.x(), a.y(), a.z(),
        p.count[b]);
  }
  out.close();
  commit_partial(path);
}

void ChannelParticleStatistics::write_state(Hdf5Writer& h5) const {
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  std::vector<double> rows;
  if (rank == 0) {
    rows.assign(columns, 0.0);
    rows[0] = double(samples_);
    for (const auto& s : sums_) rows.insert(rows.end(), s.begin(), s.end());
  }
  h5.write_rows("/particle_statistics", rows, columns);
}

void ChannelParticleStatistics::read_state(const std::filesystem::path& file) {
  const Hdf5Dataset rows = read_hdf5_dataset(file, "/particle_statistics");
  if (rows.values.size() != columns * (sums_.size() + 1))
    throw InputError(file.string() + ": its particle statistics have other bins than this grid");
  samples_ = long(rows.values[0]);
  for (std::size_t b = 0; b < sums_.size(); ++b)
    for (std::size_t q = 0; q < columns; ++q) sums_[b][q] = rows.values[columns * (b + 1) + q];
}

}  // namespace shapeflow::coupling

#include "coupling/bed_statistics.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"

namespace shapeflow::coupling {

BedStatistics::BedStatistics(const flow::StaggeredGrid& grid, double gas_density, double gravity,
                             double probe_height, double height_fraction)
    : grid_(grid),
      density_(gas_density),
      gravity_(gravity),
      probe_height_(probe_height),
      height_fraction_(height_fraction) {
  if (grid.periodic(2)) throw Error("bed statistics need a bounded vertical (z) axis");
  if (!(probe_height > grid.axis(2).centre(0) &&
        probe_height < grid.axis(2).centre(grid.cells(2) - 1)))
    throw InputError(
        fmt::format("the pressure probe at {:g} m is not between the lowest and the "
                    "highest cell centres",
                    probe_height));
  map_sums_.assign(std::size_t(grid.cells(0)) * std::size_t(grid.cells(2)), 0.0);
}

// The pressure drop over the bed, distributor to top, is the lowest cells' plus what the gas's
// pressure changes below their centres, as each model's particles feel it. Model A: they feel
// -V_p grad p, continued linearly from the two lowest cells to the distributor
// (coupling/grid_fluid.cpp); the beads below the centres take that share of their weight from
// it. Model B: they feel Archimedes' upthrust and no gas pressure, and the reactions of the beads
// below the centres go to the faces above them, so the gas's momentum balance closes at the
// lowest centres. In the study's beds this measures the gas's share of the particles' momentum
// balance to 1.3% of the weight in either model, 0.2 to 0.6% in the full bed (the lowest cells'
// own missed 1.8 to 5.4% in model A; continued, model B's overshot by 7.5%). Model A with the
// kernel's pressure force (coupling/kernel_pressure_gradient.hpp): the side adds no gradient and
// the beads' drag below the centres goes to the faces above them, so it closes there too.
double BedStatistics::below_lowest_centres(const flow::NavierStokes& flow, double lowest,
                                           double next) const {
  if (flow.volume_averaged_model() == flow::NavierStokes::VolumeAveragedModel::b ||
      pressure_force_ == PressureForce::kernel)
    return 0;
  const flow::Axis& z = grid_.axis(2);
  return (z.lower() - z.centre(0)) / (z.centre(1) - z.centre(0)) * (next - lowest);
}

BedReading BedStatistics::read(const flow::NavierStokes& flow, const dem::DemSystem& dem) const {
  const int nz = grid_.cells(2);
  std::vector<double> sums(2 * std::size_t(nz), 0.0);  // pressure sums, then cell counts
  {
    const flow::OwnedField p(grid_.dm(), flow.pressure_field());
    const flow::IndexRange& o = grid_.owned();
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i) {
          // Cell volumes differ only on a stretched grid; weigh by the cross-section's area.
          const double area = grid_.axis(0).width(i) * grid_.axis(1).width(j);
          sums[std::size_t(k)] += area * p(i, j, k);
          sums[std::size_t(nz + k)] += area;
        }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), int(sums.size()), MPI_DOUBLE, MPI_SUM, grid_.comm());
  const flow::Axis& z = grid_.axis(2);
  const double top = sums[std::size_t(nz - 1)] / sums[std::size_t(2 * nz - 1)];
  // rho (p - p_top) less the gas's weight rho g (z_top - z) between: what the particles carry.
  auto excess = [&](int k) {
    return density_ * (sums[std::size_t(k)] / sums[std::size_t(nz + k)] - top -
                       gravity_ * (z.centre(nz - 1) - z.centre(k)));
  };
  BedReading r;
  int k = 0;
  while (k + 2 < nz && z.centre(k + 1) < probe_height_) ++k;
  const double w = (probe_height_ - z.centre(k)) / (z.centre(k + 1) - z.centre(k));
  r.probe_pressure = (1 - w) * excess(k) + w * excess(k + 1);
  r.pressure_drop = excess(0) + below_lowest_centres(flow, excess(0), excess(1));
  r.bed_height = bed_height(dem, &r.mean_height);
  r.mean_abs_cos_z = mean_abs_cos_z(dem);
  return r;
}

double BedStatistics::mean_abs_cos_z(const dem::DemSystem& dem) const {
  double sums[2] = {0, 0};
  for (std::size_t i = 0; i < dem.particles.size(); ++i)
    if (!dem.types()[std::size_t(dem.particles.type[i])].is_sphere) {
      sums[0] += std::abs((dem.particles.orientation[i] * Vec3::UnitZ()).z());
      sums[1] += 1;
    }
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, grid_.comm());
  return sums[1] > 0 ? sums[0] / sums[1] : 0.0;
}

double BedStatistics::bed_height(const dem::DemSystem& dem, double* mean) const {
  // Centres binned a quarter of a cell fine: the height within a bin's width.
  const flow::Axis& z = grid_.axis(2);
  const int bins = 4 * z.cells();
  std::vector<double> counts(std::size_t(bins) + 1, 0.0);  // the last: the sum of heights
  for (std::size_t i = 0; i < dem.particles.size(); ++i) {
    const double height = dem.particles.position[i].z() - z.lower();
    counts[std::size_t(std::clamp(int(height / z.length() * bins), 0, bins - 1))] += 1;
    counts.back() += height;
  }
  MPI_Allreduce(MPI_IN_PLACE, counts.data(), int(counts.size()), MPI_DOUBLE, MPI_SUM, grid_.comm());
  double total = 0;
  for (int b = 0; b < bins; ++b) total += counts[std::size_t(b)];
  *mean = total > 0 ? counts.back() / total : 0.0;
  if (total == 0) return 0;
  const double wanted = height_fraction_ * total;
  double below = 0;
  for (int b = 0; b < bins; ++b) {
    const double in_bin = counts[std::size_t(b)];
    if (below + in_bin >= wanted)
      return z.length() / bins * (b + (wanted - below) / std::max(in_bin, 1.0));
    below += in_bin;
  }
  return z.length();
}

void BedStatistics::accumulate(const VoidFraction& voidage, const dem::DemSystem& dem) {
  const int nx = grid_.cells(0);
  std::vector<double> sample(map_sums_.size() + orientation_sums_.size(), 0.0);
  {
    const flow::OwnedField eps(grid_.dm(), voidage.voidage());
    const flow::IndexRange& o = grid_.owned();
    const double depth = grid_.axis(1).length();
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i)
          sample[std::size_t(k) * std::size_t(nx) + std::size_t(i)] +=
              eps(i, j, k) * grid_.axis(1).width(j) / depth;
  }
  double* orientation = sample.data() + map_sums_.size();
  const dem::Particles& p = dem.particles;
  const auto& types = dem.types();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (types[std::size_t(p.type[i])].is_sphere) continue;
    const Vec3 axis = p.orientation[i] * Vec3::UnitZ();
    const double c = std::abs(axis.z());
    orientation[std::clamp(int(c * cosine_bin_count), 0, cosine_bin_count - 1)] += 1;
    for (int d = 0; d < 3; ++d) orientation[cosine_bin_count + d] += std::abs(axis(d));
    orientation[cosine_bin_count + 3] += 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, sample.data(), int(sample.size()), MPI_DOUBLE, MPI_SUM, grid_.comm());
  for (std::size_t q = 0; q < map_sums_.size(); ++q) map_sums_[q] += sample[q];
  for (std::size_t q = 0; q < orientation_sums_.size(); ++q) orientation_sums_[q] += orientation[q];
  ++samples_;
}

BedAverages BedStatistics::averages() const {
  BedAverages a;
  a.samples = samples_;
  const int nx = grid_.cells(0), nz = grid_.cells(2);
  const double n = std::max(1.0, double(samples_));
  const flow::Axis& x = grid_.axis(0);
  for (int k = 0; k < nz; ++k) {
    a.height.push_back(grid_.axis(2).centre(k));
    double row = 0;
    for (int i = 0; i < nx; ++i) {
      const double eps = map_sums_[std::size_t(k) * std::size_t(nx) + std::size_t(i)] / n;
      a.map.push_back(eps);
      row += eps * x.width(i) / x.length();
    }
    a.voidage.push_back(row);
  }
  const double oriented = orientation_sums_[cosine_bin_count + 3];
  for (int b = 0; b < cosine_bin_count; ++b) {
    a.cosine_bins.push_back((b + 0.5) / cosine_bin_count);
    a.cosine_density.push_back(
        oriented > 0 ? orientation_sums_[std::size_t(b)] * cosine_bin_count / oriented : 0.0);
  }
  if (oriented > 0)
    for (int d = 0; d < 3; ++d)
      a.mean_direction_cosine(d) = orientation_sums_[std::size_t(cosine_bin_count + d)] / oriented;
  a.oriented_per_sample = oriented / n;
  return a;
}

void BedStatistics::write_state(Hdf5Writer& h5) const {
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  std::vector<double> rows;
  if (rank == 0) {
    rows.push_back(double(samples_));
    rows.insert(rows.end(), orientation_sums_.begin(), orientation_sums_.end());
    rows.insert(rows.end(), map_sums_.begin(), map_sums_.end());
  }
  h5.write_rows("/bed_statistics", rows, 1);
}

void BedStatistics::read_state(const std::filesystem::path& file) {
  const Hdf5Dataset rows = read_hdf5_dataset(file, "/bed_statistics");
  if (rows.values.size() != 1 + orientation_sums_.size() + map_sums_.size())
    throw InputError(file.string() + ": its bed statistics are of another grid");
  samples_ = long(rows.values[0]);
  std::copy_n(rows.values.begin() + 1, orientation_sums_.size(), orientation_sums_.begin());
  std::copy(rows.values.begin() + 1 + long(orientation_sums_.size()), rows.values.end(),
            map_sums_.begin());
}

void BedStatistics::write(const std::filesystem::path& dir) const {
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  const BedAverages a = averages();
  const int nx = grid_.cells(0);
  {
    Hdf5Writer h5(dir / "statistics.h5", grid_.comm());
    h5.attribute("samples", double(a.samples));
    std::vector<double> rows;
    if (rank == 0)
      for (std::size_t k = 0; k < a.height.size(); ++k)
        rows.insert(rows.end(), {a.height[k], a.voidage[k]});
    h5.write_rows("/voidage_profile", rows, 2);
    h5.attribute("voidage_profile/columns", "height (m), voidage over the cross section");
    rows.clear();
    if (rank == 0) rows = a.map;
    h5.write_rows("/voidage_map", rows, nx);
    h5.attribute("voidage_map/columns",
                 "voidage averaged over the depth: one row per cell layer from the distributor up, "
                 "one column per cell across the width");
    h5.attribute("voidage_map/width", grid_.axis(0).length());
    h5.attribute("voidage_map/height", grid_.axis(2).length());
    rows.clear();
    if (rank == 0)
      for (std::size_t b = 0; b < a.cosine_bins.size(); ++b)
        rows.insert(rows.end(), {a.cosine_bins[b], a.cosine_density[b]});
    h5.write_rows("/orientation", rows, 2);
    h5.attribute("orientation/columns",
                 "|cos| of the symmetry axis to the vertical (bin centre), probability density "
                 "(1 everywhere for random orientations)");
    for (int d = 0; d < 3; ++d)
      h5.attribute(fmt::format("orientation/mean_cos_{}", "xyz"[d]), a.mean_direction_cosine(d));
    h5.close();
  }
  if (rank != 0) return;
  {
    std::ofstream out(partial_path(dir / "voidage_profile.csv"));
    out << "height,voidage\n";
    for (std::size_t k = 0; k < a.height.size(); ++k)
      out << fmt::format("{:.8g},{:.12g}\n", a.height[k], a.voidage[k]);
  }
  commit_partial(dir / "voidage_profile.csv");
  {
    std::ofstream out(partial_path(dir / "orientation.csv"));
    out << "abs_cos_vertical,probability_density\n";
    for (std::size_t b = 0; b < a.cosine_bins.size(); ++b)
      out << fmt::format("{:.4g},{:.10g}\n", a.cosine_bins[b], a.cosine_density[b]);
  }
  commit_partial(dir / "orientation.csv");
}

}  // namespace shapeflow::coupling

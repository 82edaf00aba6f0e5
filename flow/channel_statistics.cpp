#include "flow/channel_statistics.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

ChannelStatistics::ChannelStatistics(const StaggeredGrid& grid)
    : grid_(grid), sums_(std::size_t(grid.cells(1)), std::array<double, 7>{}) {
  if (!grid.periodic(0) || !grid.periodic(2) || grid.periodic(1))
    throw Error("channel statistics need x and z periodic and y bounded");
  plane_area_ = grid.axis(0).length() * grid.axis(2).length();
}

void ChannelStatistics::accumulate(const NavierStokes& flow) {
  LocalField u0(grid_.dm(), flow.velocity(0)), u1(grid_.dm(), flow.velocity(1)),
      u2(grid_.dm(), flow.velocity(2));
  const LocalField* u[3] = {&u0, &u1, &u2};
  std::vector<std::array<double, 7>> sample(sums_.size(), std::array<double, 7>{});
  for_owned(grid_, [&](const std::array<int, 3>& n) {
    double centre[3];
    for (int c = 0; c < 3; ++c) centre[c] = 0.5 * (u[c]->at(n) + u[c]->at(shifted(n, c, 1)));
    const double area = grid_.axis(0).width(n[0]) * grid_.axis(2).width(n[2]);
    auto& s = sample[std::size_t(n[1])];
    s[0] += area * centre[0];
    s[1] += area * centre[1];
    s[2] += area * centre[2];
    s[3] += area * centre[0] * centre[0];
    s[4] += area * centre[1] * centre[1];
    s[5] += area * centre[2] * centre[2];
    s[6] += area * centre[0] * centre[1];
  });
  MPI_Allreduce(MPI_IN_PLACE, sample.data()->data(), int(7 * sample.size()), MPI_DOUBLE, MPI_SUM,
                grid_.comm());
  for (std::size_t j = 0; j < sums_.size(); ++j)
    for (int q = 0; q < 7; ++q) sums_[j][std::size_t(q)] += sample[j][std::size_t(q)];
  ++samples_;
}

ChannelProfile ChannelStatistics::profile() const {
  ChannelProfile p;
  const double weight = samples_ > 0 ? 1.0 / (double(samples_) * plane_area_) : 0.0;
  for (std::size_t j = 0; j < sums_.size(); ++j) {
    const auto& s = sums_[j];
    const double u = s[0] * weight, v = s[1] * weight, w = s[2] * weight;
    p.y.push_back(grid_.axis(1).centre(int(j)));
    p.u.push_back(u);
    p.v.push_back(v);
    p.w.push_back(w);
    p.uu.push_back(std::max(0.0, s[3] * weight - u * u));
    p.vv.push_back(std::max(0.0, s[4] * weight - v * v));
    p.ww.push_back(std::max(0.0, s[5] * weight - w * w));
    p.uv.push_back(s[6] * weight - u * v);
  }
  return p;
}

void ChannelStatistics::write_csv(const std::filesystem::path& path, double nu,
                                  double u_tau) const {
  const ChannelProfile p = profile();
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  if (rank != 0) return;
  std::ofstream out(partial_path(path));
  if (!out) throw Error("could not write " + partial_path(path).string());
  out << "y,y_plus,u,v,w,uu,vv,ww,uv,u_plus,u_rms_plus,v_rms_plus,w_rms_plus,uv_plus\n";
  const double lower = grid_.axis(1).lower(), upper = grid_.axis(1).upper();
  const double t = u_tau > 0 ? u_tau : 1.0;
  for (std::size_t j = 0; j < p.y.size(); ++j) {
    const double wall = std::min(p.y[j] - lower, upper - p.y[j]);
    out << fmt::format(
        "{:.10g},{:.6g},{:.10g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
        "{:.6g},{:.6g},{:.6g},{:.6g}\n",
        p.y[j], wall * u_tau / nu, p.u[j], p.v[j], p.w[j], p.uu[j], p.vv[j], p.ww[j], p.uv[j],
        p.u[j] / t, std::sqrt(p.uu[j]) / t, std::sqrt(p.vv[j]) / t, std::sqrt(p.ww[j]) / t,
        -p.uv[j] / (t * t));
  }
  out.close();
  commit_partial(path);
}

void ChannelStatistics::write_state(Hdf5Writer& h5) const {
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  std::vector<double> rows;
  if (rank == 0) {
    rows.assign(7, 0.0);
    rows[0] = double(samples_);
    for (const auto& s : sums_) rows.insert(rows.end(), s.begin(), s.end());
  }
  h5.write_rows("/channel_statistics", rows, 7);
}

void ChannelStatistics::read_state(const std::filesystem::path& file) {
  const Hdf5Dataset rows = read_hdf5_dataset(file, "/channel_statistics");
  if (rows.values.size() != 7 * (sums_.size() + 1))
    throw InputError(file.string() + ": its channel statistics have " +
                     std::to_string(rows.values.size() / 7 - 1) + " rows, the grid " +
                     std::to_string(sums_.size()));
  samples_ = long(rows.values[0]);
  for (std::size_t j = 0; j < sums_.size(); ++j)
    for (std::size_t q = 0; q < 7; ++q) sums_[j][q] = rows.values[7 * (j + 1) + q];
}

}  // namespace shapeflow::flow

// A warm start from a checkpoint of another grid (docs/flow.md, "Starting from another grid"):
// each unknown of this grid takes the trilinear interpolant of the checkpoint's field at its own
// node, so that a finer grid of a grid study starts from the coarser run's converged flow instead
// of from rest. The interpolant is second-order accurate (tests/flow/test_interpolated_start.cpp);
// the first projection removes the divergence it leaves on the new grid.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

namespace {

// The checkpoint's grid, one Axis per direction from its stored faces and periodicity (written
// by write_state since 2026-12-22).
using CheckpointAxes = std::array<Axis, 3>;

CheckpointAxes read_axes(const std::filesystem::path& file) {
  CheckpointAxes axes;
  for (int d = 0; d < 3; ++d) {
    std::vector<double> faces = read_hdf5_dataset(file, "/faces_" + std::to_string(d)).values;
    const bool periodic = read_hdf5_attribute(file, "periodic_" + std::to_string(d)) != 0;
    try {
      axes[d] = Axis(std::move(faces), periodic);
    } catch (const Error& e) {
      throw InputError(
          fmt::format("{}: its faces along {}: {}", file.string(), "xyz"[d], e.what()));
    }
  }
  return axes;
}

// A value f(x) = (1 - weight) f[lower] + weight f[upper] of samples at the sorted `nodes`; beyond
// the first or last node of a bounded direction the end value holds (the half cell at a wall or an
// outflow), along a periodic one the nodes wrap with the period.
struct Bracket {
  int lower = 0, upper = 0;
  double weight = 0;
};

Bracket bracket(const std::vector<double>& nodes, bool periodic, double period, double x) {
  const int n = int(nodes.size());
  if (periodic) {
    x = nodes.front() + std::fmod(x - nodes.front(), period);
    if (x < nodes.front()) x += period;
  } else if (n == 1 || x <= nodes.front()) {
    return {};
  } else if (x >= nodes.back()) {
    return {n - 1, n - 1, 0};
  }
  const int upper = int(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin());
  const int lower = upper - 1;
  const double x_upper = upper < n ? nodes[upper] : nodes.front() + period;
  return {lower, upper % n, (x - nodes[lower]) / (x_upper - nodes[lower])};
}

// One field of the checkpoint (component c of the velocity, or the pressure), read in full.
class CheckpointField {
 public:
  CheckpointField(const std::filesystem::path& file, const std::string& name,
                  const CheckpointAxes& axes, int c)
      : axes_(axes), values_(read_hdf5_dataset(file, name).values) {
    for (int d = 0; d < 3; ++d) {
      for (int i = 0; i < axes[d].cells(); ++i)
        nodes_[d].push_back(c == d ? axes[d].face(i) : axes[d].centre(i));
    }
    if (values_.size() != std::size_t(axes[0].cells()) * axes[1].cells() * axes[2].cells())
      throw InputError(fmt::format("{}: {} holds {} values, its faces {} x {} x {} cells",
                                   file.string(), name, values_.size(), axes[0].cells(),
                                   axes[1].cells(), axes[2].cells()));
  }

  double at(const Vec3& x) const {
    std::array<Bracket, 3> b;
    for (int d = 0; d < 3; ++d)
      b[d] = bracket(nodes_[d], axes_[d].periodic(), axes_[d].length(), x(d));
    double value = 0;
    for (int corner = 0; corner < 8; ++corner) {
      std::array<int, 3> index{};
      double weight = 1;
      for (int d = 0; d < 3; ++d) {
        const bool upper = corner >> d & 1;
        index[d] = upper ? b[d].upper : b[d].lower;
        weight *= upper ? b[d].weight : 1 - b[d].weight;
      }
      if (weight != 0)
        value += weight *
                 values_[(std::size_t(index[2]) * axes_[1].cells() + index[1]) * axes_[0].cells() +
                         index[0]];
    }
    return value;
  }

 private:
  const CheckpointAxes& axes_;
  std::array<std::vector<double>, 3> nodes_;
  std::vector<double> values_;
};

}  // namespace

bool NavierStokes::checkpoint_on_this_grid(const std::filesystem::path& file) const {
  bool same = true;
  for (int d = 0; d < 3; ++d)
    same &= std::lround(read_hdf5_attribute(file, "cells_" + std::to_string(d))) == grid_.cells(d);
  if (!same || !hdf5_has_object(file, "/faces_0")) return same;
  const CheckpointAxes axes = read_axes(file);
  for (int d = 0; d < 3; ++d) same &= axes[d].cells() == grid_.cells(d);
  for (int d = 0; d < 3 && same; ++d)
    for (int i = 0; i <= grid_.cells(d); ++i)
      same &= std::abs(axes[d].face(i) - grid_.axis(d).face(i)) <= 1e-12 * grid_.axis(d).length();
  return same;
}

void NavierStokes::start_interpolated_from(const std::filesystem::path& file) {
  const auto started = std::chrono::steady_clock::now();
  if (!hdf5_has_object(file, "/faces_0"))
    throw InputError(fmt::format(
        "{}: the checkpoint's grid has {:.0f} x {:.0f} x {:.0f} cells, this case's {} x {} x {}, "
        "and the file predates the cell faces that an interpolation needs (written since "
        "2026-12-22)",
        file.string(), read_hdf5_attribute(file, "cells_0"), read_hdf5_attribute(file, "cells_1"),
        read_hdf5_attribute(file, "cells_2"), grid_.cells(0), grid_.cells(1), grid_.cells(2)));
  const CheckpointAxes axes = read_axes(file);
  for (int d = 0; d < 3; ++d) {
    if (axes[d].periodic() != grid_.periodic(d))
      throw InputError(
          fmt::format("{}: the checkpoint's grid is {}periodic along {}, this case's "
                      "is {}",
                      file.string(), axes[d].periodic() ? "" : "not ", "xyz"[d],
                      grid_.periodic(d) ? "periodic" : "not"));
    if (grid_.periodic(d) &&
        std::abs(axes[d].length() - grid_.axis(d).length()) > 1e-12 * grid_.axis(d).length())
      throw InputError(fmt::format("{}: the checkpoint's period along {} is {:g}, this case's {:g}",
                                   file.string(), "xyz"[d], axes[d].length(),
                                   grid_.axis(d).length()));
  }
  for (int c = 0; c < 3; ++c) {
    const CheckpointField source(file, "/velocity_" + std::to_string(c), axes, c);
    {
      OwnedField u(grid_.dm(), velocity_[c]);
      for_owned(grid_, [&](const std::array<int, 3>& n) {
        const Vec3 at = grid_.position(c, n[0], n[1], n[2]);
        u(n[0], n[1], n[2]) = grid_.boundary_face(c, n[c])
                                  ? grid_.boundaries().normal_velocity(c, n[c] == 0 ? 0 : 1, at)
                                  : source.at(at);
      });
    }
    // An outflow side evolves with the flow: it starts from the checkpoint's flow there (the end
    // value of the interpolant, the last face inside), the others keep their prescribed values.
    for (int side = 0; side < 2 && !grid_.periodic(c); ++side)
      if (grid_.boundaries().side[c][side].kind == BoundaryKind::outflow)
        set_side_normal(c, side, [&](const Vec3& x) { return source.at(x); });
  }
  const CheckpointField p(file, "/pressure", axes, pressure);
  set_pressure([&](const Vec3& x) { return p.at(x); });
  for (int c = 0; c < 3; ++c) PETSC_CHECK(VecSet(convection_old_[c], 0.0));
  PETSC_CHECK(VecSet(phi_, 0.0));
  spdlog::info("flow interpolated from {} x {} x {} cells to this grid's {} x {} x {} in {:.1f} s",
               axes[0].cells(), axes[1].cells(), axes[2].cells(), grid_.cells(0), grid_.cells(1),
               grid_.cells(2),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

}  // namespace shapeflow::flow

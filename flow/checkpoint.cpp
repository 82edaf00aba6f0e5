// Checkpoints of NavierStokes (docs/flow.md): everything the next step reads, so that a restarted
// run continues bit for bit on the same ranks. The fields are stored by global index, so that a
// checkpoint also restarts on another number of ranks (to solver tolerance: the decomposition
// changes the preconditioner).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

namespace {
// The side values of a non-periodic side over the in-plane indices, including the ghost
// layers beyond a non-periodic in-plane direction (they evolve with the outflow too); a periodic
// in-plane direction's ghosts are copies of the wrapped indices.
struct SideLayout {
  std::array<int, 2> offset{}, extent{};
  SideLayout(const StaggeredGrid& grid, int d) {
    for (int k = 0; k < 2; ++k) {
      const int e = (d + 1 + k) % 3;
      offset[k] = grid.periodic(e) ? 0 : grid.ghost_layers();
      extent[k] = grid.cells(e) + 2 * offset[k];
    }
  }
};

std::string side_name(int d, int side) {
  return "/side_" + std::to_string(d) + "_" + std::to_string(side);
}

const std::string pressure_on_gmres_key = "pressure_solve_on_gmres";
std::string velocity_on_gmres_key(int c) {
  return "velocity_solve_on_gmres_" + std::to_string(c);
}
}  // namespace

void NavierStokes::write_state(Hdf5Writer& h5) const {
  h5.attribute("time", time_);
  h5.attribute("steps", double(steps_));
  h5.attribute(pressure_on_gmres_key, pressure_on_gmres_ ? 1.0 : 0.0);
  for (int c = 0; c < 3; ++c)
    h5.attribute(velocity_on_gmres_key(c), velocity_on_gmres_[c] ? 1.0 : 0.0);
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  for (int d = 0; d < 3; ++d) {
    h5.attribute("cells_" + std::to_string(d), double(grid_.cells(d)));
    // The faces let a run on another grid start from this one (flow/interpolated_start.cpp).
    h5.attribute("periodic_" + std::to_string(d), grid_.periodic(d) ? 1.0 : 0.0);
    const std::vector<double> none;
    h5.write_rows("/faces_" + std::to_string(d), rank == 0 ? grid_.axis(d).faces() : none, 1);
  }
  PetscInt xs, ys, zs, xm, ym, zm;
  PETSC_CHECK(DMDAGetCorners(grid_.dm(), &xs, &ys, &zs, &xm, &ym, &zm));
  const std::array<hsize_t, 3> global{hsize_t(grid_.cells(2)), hsize_t(grid_.cells(1)),
                                      hsize_t(grid_.cells(0))};
  const std::array<hsize_t, 3> start{hsize_t(zs), hsize_t(ys), hsize_t(xs)};
  const std::array<hsize_t, 3> count{hsize_t(zm), hsize_t(ym), hsize_t(xm)};
  auto write = [&](const std::string& name, Vec v) {
    const PetscScalar* values;  // the owned box, x fastest: the dataset's own order
    PETSC_CHECK(VecGetArrayRead(v, &values));
    PetscInt size;
    PETSC_CHECK(VecGetLocalSize(v, &size));
    h5.write_block(name, global, start, count, 1, std::span<const double>(values, size));
    PETSC_CHECK(VecRestoreArrayRead(v, &values));
  };
  for (int c = 0; c < 3; ++c) {
    write("/velocity_" + std::to_string(c), velocity_[c]);
    write("/convection_old_" + std::to_string(c), convection_old_[c]);
  }
  write("/pressure", pressure_);
  write("/pressure_increment", phi_);

  const IndexRange& o = grid_.owned();
  const IndexRange& g = grid_.ghosted();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2 && !grid_.periodic(d); ++side) {
      const SideLayout layout(grid_, d);
      const bool touches = side == 0 ? o.begin[d] == 0 : o.end[d] == grid_.cells(d);
      // This rank's share: its owned in-plane range, widened over the ghost layers at the edges.
      std::array<int, 2> first{}, last{};
      for (int k = 0; k < 2; ++k) {
        const int e = (d + 1 + k) % 3;
        first[k] = layout.offset[k] && o.begin[e] == 0 ? g.begin[e] : o.begin[e];
        last[k] = layout.offset[k] && o.end[e] == grid_.cells(e) ? g.end[e] : o.end[e];
      }
      std::vector<double> values;
      if (touches)
        for (int a = first[0]; a < last[0]; ++a)
          for (int b = first[1]; b < last[1]; ++b) values.push_back(side_normal_[d][side].at(a, b));
      const std::array<hsize_t, 3> side_global{1, hsize_t(layout.extent[0]),
                                               hsize_t(layout.extent[1])};
      const std::array<hsize_t, 3> side_start{0, hsize_t(first[0] + layout.offset[0]),
                                              hsize_t(first[1] + layout.offset[1])};
      const std::array<hsize_t, 3> side_count{touches ? 1u : 0u, hsize_t(last[0] - first[0]),
                                              hsize_t(last[1] - first[1])};
      h5.write_block(side_name(d, side), side_global, side_start, side_count, 1, values);
    }
}

void NavierStokes::read_state(const std::filesystem::path& file) {
  read_fields(file);
  resume_fallbacks(file);
}

void NavierStokes::read_fields(const std::filesystem::path& file) {
  for (int d = 0; d < 3; ++d)
    if (std::lround(read_hdf5_attribute(file, "cells_" + std::to_string(d))) != grid_.cells(d))
      throw InputError(fmt::format(
          "{}: the checkpoint's grid has {:.0f} cells along {}, this case's {}", file.string(),
          read_hdf5_attribute(file, "cells_" + std::to_string(d)), "xyz"[d], grid_.cells(d)));
  time_ = read_hdf5_attribute(file, "time");
  steps_ = std::lround(read_hdf5_attribute(file, "steps"));
  PetscInt xs, ys, zs, xm, ym, zm;
  PETSC_CHECK(DMDAGetCorners(grid_.dm(), &xs, &ys, &zs, &xm, &ym, &zm));
  auto read = [&](const std::string& name, Vec v) {
    const Hdf5Dataset data = read_hdf5_dataset(file, name);
    OwnedField field(grid_.dm(), v);
    for (int k = zs; k < zs + zm; ++k)
      for (int j = ys; j < ys + ym; ++j)
        for (int i = xs; i < xs + xm; ++i)
          field(i, j, k) = data.values[(std::size_t(k) * grid_.cells(1) + j) * grid_.cells(0) + i];
  };
  for (int c = 0; c < 3; ++c) {
    read("/velocity_" + std::to_string(c), velocity_[c]);
    read("/convection_old_" + std::to_string(c), convection_old_[c]);
  }
  read("/pressure", pressure_);
  read("/pressure_increment", phi_);

  const IndexRange& o = grid_.owned();
  const IndexRange& g = grid_.ghosted();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2 && !grid_.periodic(d); ++side) {
      const bool touches = side == 0 ? o.begin[d] == 0 : o.end[d] == grid_.cells(d);
      if (!touches) continue;
      const SideLayout layout(grid_, d);
      const Hdf5Dataset data = read_hdf5_dataset(file, side_name(d, side));
      auto index = [&](int k, int a) {
        const int e = (d + 1 + k) % 3, n = grid_.cells(e);
        return layout.offset[k] ? a + layout.offset[k] : ((a % n) + n) % n;
      };
      for (int a = g.begin[(d + 1) % 3]; a < g.end[(d + 1) % 3]; ++a)
        for (int b = g.begin[(d + 2) % 3]; b < g.end[(d + 2) % 3]; ++b)
          side_normal_[d][side].at(a, b) =
              data.values[std::size_t(index(0, a)) * layout.extent[1] + index(1, b)];
    }
}

// A checkpoint without the keys reads as "no fallback": before c01040b a breakdown stopped the
// run, and from then until the keys came (2026-12-24) a resumed run went back to CG.
void NavierStokes::resume_fallbacks(const std::filesystem::path& file) {
  int rank;
  MPI_Comm_rank(grid_.comm(), &rank);
  auto resume = [&](KSP ksp, const std::string& key, const char* what, bool& on_gmres) {
    if (read_hdf5_attribute_or(file, key, 0) == 0 || !ksp) return;
    PetscBool cg = PETSC_FALSE;
    PETSC_CHECK(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(ksp), KSPCG, &cg));
    if (!cg) return;  // a method chosen for the resumed run stays
    PETSC_CHECK(KSPSetType(ksp, KSPGMRES));
    on_gmres = true;
    if (rank == 0)
      spdlog::info("{}: CG had broken down in the {} solve; GMRES solves it in this run too",
                   file.string(), what);
  };
  resume(direct_poisson_ ? nullptr : poisson_solver_.get(), pressure_on_gmres_key, "pressure",
         pressure_on_gmres_);
  for (int c = 0; c < 3; ++c)
    resume(direct_velocity_[c] ? nullptr : momentum_solver_[c].get(), velocity_on_gmres_key(c),
           "velocity", velocity_on_gmres_[c]);
}

// A warm start is another run: its solvers start as its case sets them.
void NavierStokes::start_from(const std::filesystem::path& file) {
  if (checkpoint_on_this_grid(file))
    read_fields(file);
  else
    start_interpolated_from(file);
  time_ = 0;
  steps_ = 0;
}

}  // namespace shapeflow::flow

#include "flow/staggered_grid.hpp"

#include <cmath>

namespace shapeflow::flow {

StaggeredGrid::StaggeredGrid(MPI_Comm comm, std::array<Axis, 3> axes, Boundaries boundaries,
                             int stencil_width, std::array<int, 3> layout)
    : comm_(comm),
      axes_(std::move(axes)),
      boundaries_(std::move(boundaries)),
      ghost_layers_(stencil_width) {
  boundaries_.validate();
  DMBoundaryType type[3];
  for (int d = 0; d < 3; ++d) {
    axes_[d] = Axis(axes_[d].faces(), periodic(d));
    type[d] = periodic(d) ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_GHOSTED;
    if (cells(d) < stencil_width && periodic(d))
      throw Error("a periodic direction needs at least as many cells as the stencil width");
  }
  auto ranks = [&](int d) {
    return layout[std::size_t(d)] > 0 ? layout[std::size_t(d)] : PETSC_DECIDE;
  };
  PETSC_CHECK(DMDACreate3d(comm, type[0], type[1], type[2], DMDA_STENCIL_BOX, cells(0), cells(1),
                           cells(2), ranks(0), ranks(1), ranks(2), 1, stencil_width, nullptr,
                           nullptr, nullptr, dm_.out()));
  PETSC_CHECK(DMSetUp(dm_));
  PetscInt b[3], n[3], gb[3], gn[3];
  PETSC_CHECK(DMDAGetCorners(dm_, &b[0], &b[1], &b[2], &n[0], &n[1], &n[2]));
  PETSC_CHECK(DMDAGetGhostCorners(dm_, &gb[0], &gb[1], &gb[2], &gn[0], &gn[1], &gn[2]));
  for (int d = 0; d < 3; ++d) {
    owned_.begin[d] = int(b[d]);
    owned_.end[d] = int(b[d] + n[d]);
    ghosted_.begin[d] = int(gb[d]);
    ghosted_.end[d] = int(gb[d] + gn[d]);
  }
  for (int d = 0; d < 3; ++d)
    for (int same = 0; same < 2; ++same) {
      const int c = same ? d : (d + 1) % 3;
      for (int i = -table_ghosts; i <= cells(d) + table_ghosts; ++i) {
        nodes_[same][d].push_back(compute_node(c, d, i));
        widths_[same][d].push_back(compute_control_width(c, d, i));
      }
    }
  for (int d = 0; d < 3; ++d)
    for (int i = -table_ghosts; i <= cells(d) + table_ghosts; ++i)
      face_weights_[d].push_back(compute_face_weight(d, i));
}

double StaggeredGrid::compute_node(int c, int d, int index) const {
  const Axis& a = axes_[d];
  const int n = a.cells();
  if (c == d) {
    if (periodic(d)) {
      const int wraps = int(std::floor(double(index) / n));
      return a.face(index - wraps * n) + wraps * a.length();
    }
    return a.face(std::clamp(index, 0, n));
  }
  if (!periodic(d) && (index < 0 || index >= n)) return index < 0 ? a.lower() : a.upper();
  return a.centre_wrapped(index);
}

double StaggeredGrid::compute_face_weight(int d, int index) const {
  const int other = (d + 1) % 3;  // any component staggered across d: its nodes are the centres
  const double a = node(other, d, index - 1), b = node(other, d, index);
  return (node(d, d, index) - a) / (b - a);
}

double StaggeredGrid::compute_control_width(int c, int d, int index) const {
  const Axis& a = axes_[d];
  if (c == d) return a.centre_wrapped(index) - a.centre_wrapped(index - 1);
  return a.width_wrapped(index);
}

}  // namespace shapeflow::flow

#pragma once
// The staggered Cartesian grid distributed by PETSc: one DMDA of cells (dof 1) carries the
// pressure and, by index convention, each velocity component: u_c(i, j, k) lives on the lower
// face of cell (i, j, k) in direction c (at x_c = face_c(i), the other coordinates at the cell
// centre). Along a non-periodic direction c the face index 0 (owned) and n (a ghost) are the two
// boundary faces, whose values are prescribed. Ghost cells outside a non-periodic side hold the
// boundary value of the tangential components.
#include <petscdmda.h>

#include <array>
#include <vector>

#include "core/math.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "flow/axis.hpp"
#include "flow/boundary.hpp"

namespace shapeflow::flow {

inline constexpr int pressure = 3;  // the "component" index of cell-centred fields

struct IndexRange {
  std::array<int, 3> begin{}, end{};  // [begin, end) per direction
  int size(int d) const { return end[d] - begin[d]; }
};

class StaggeredGrid {
 public:
  // `layout`: ranks along x, y, z (0: PETSc decides, as for all three by default).
  StaggeredGrid(MPI_Comm comm, std::array<Axis, 3> axes, Boundaries boundaries,
                int stencil_width = 2, std::array<int, 3> layout = {0, 0, 0});

  MPI_Comm comm() const { return comm_; }
  DM dm() const { return dm_; }
  const Axis& axis(int d) const { return axes_[d]; }
  const Boundaries& boundaries() const { return boundaries_; }
  int cells(int d) const { return axes_[d].cells(); }
  long cell_count() const { return long(cells(0)) * cells(1) * cells(2); }
  const IndexRange& owned() const { return owned_; }
  const IndexRange& ghosted() const { return ghosted_; }
  int ghost_layers() const { return ghost_layers_; }  // the DMDA's stencil width
  bool periodic(int d) const { return boundaries_.periodic(d); }

  // Coordinate along d of the unknown of component c at index `index` along d: a face if d == c,
  // a cell centre otherwise; periodic ghosts are shifted by the period, and the ghosts beyond a
  // non-periodic side (for c != d) sit on the side itself.
  // Tabulated over the ghosted range (the convective and viscous terms ask for them at every
  // point), computed beyond it.
  double node(int c, int d, int index) const {
    const std::vector<double>& table = nodes_[c == d][d];
    const int k = index + table_ghosts;
    return k >= 0 && k < int(table.size()) ? table[k] : compute_node(c, d, index);
  }
  Vec3 position(int c, int i, int j, int k) const {
    return {node(c, 0, i), node(c, 1, j), node(c, 2, k)};
  }
  // Extent along d of the control volume of component c's unknown at `index`: between the
  // neighbouring centres if d == c, the cell itself otherwise.
  double control_width(int c, int d, int index) const {
    const std::vector<double>& table = widths_[c == d][d];
    const int k = index + table_ghosts;
    return k >= 0 && k < int(table.size()) ? table[k] : compute_control_width(c, d, index);
  }
  // The weight of centre i (against centre i - 1) in the linear interpolation of a cell-centred
  // quantity along d to face i of d; tabulated like the nodes.
  double face_weight(int d, int index) const {
    const std::vector<double>& table = face_weights_[d];
    const int k = index + table_ghosts;
    return k >= 0 && k < int(table.size()) ? table[k] : compute_face_weight(d, index);
  }
  // Whether component c's unknown at index i along c is a boundary face (its value prescribed).
  bool boundary_face(int c, int i) const {
    return c < 3 && !periodic(c) && (i == 0 || i == cells(c));
  }

 private:
  double compute_node(int c, int d, int index) const;
  double compute_control_width(int c, int d, int index) const;
  double compute_face_weight(int d, int index) const;
  static constexpr int table_ghosts = 4;  // indices -4 .. n + 4 along each direction
  std::array<std::array<std::vector<double>, 3>, 2> nodes_, widths_;  // [c == d][d][index + 4]
  std::array<std::vector<double>, 3> face_weights_;                   // [d][index + 4]
  MPI_Comm comm_;
  std::array<Axis, 3> axes_;
  Boundaries boundaries_;
  int ghost_layers_;
  PetscDmHandle dm_;
  IndexRange owned_, ghosted_;
};

}  // namespace shapeflow::flow

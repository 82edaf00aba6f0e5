#pragma once
// Spatial domain decomposition of the particles: the box is cut into a grid of rank boxes, rank
// (i, j, k) of a P_x x P_y x P_z grid owning the particles whose centre lies in
// [cut_x[i], cut_x[i+1]) x [cut_y[j], cut_y[j+1]) x [cut_z[k], cut_z[k+1]). The ranks are numbered
// x fastest, as PETSc's DMDA numbers them, so that the cuts of a DMDA's ownership ranges make
// each rank own the particles inside its own part of the fluid grid.
#include <mpi.h>
#include <petscdm.h>

#include <array>
#include <vector>

#include "core/math.hpp"
#include "dem/domain.hpp"

namespace shapeflow::dem {

class Decomposition {
 public:
  // One rank owning everything (MPI_COMM_SELF).
  explicit Decomposition(const Domain& domain);
  // cuts[k]: P_k + 1 increasing coordinates from domain.lower(k) to domain.upper(k), with
  // P_x P_y P_z the size of comm.
  Decomposition(MPI_Comm comm, const Domain& domain, std::array<std::vector<double>, 3> cuts);
  // PETSc's partition (DMDA, PETSC_DECIDE) of a grid of `cells` uniform cells over comm's ranks.
  // The partition of a distributed grid: `faces[k]` are the M_k + 1 cell-face coordinates of the
  // DMDA's axis k (uniform or stretched), so that each rank owns the particles in its own cells.
  // `comm` is the one the DMDA was made on (PETSc's own copy of it ends with the DMDA).
  static Decomposition from_dmda(MPI_Comm comm, DM da, const Domain& domain,
                                 const std::array<std::vector<double>, 3>& faces);
  // `layout`: ranks along each axis, 0 where PETSc decides.
  static Decomposition from_petsc(MPI_Comm comm, const Domain& domain,
                                  const std::array<int, 3>& cells,
                                  const std::array<int, 3>& layout = {0, 0, 0});
  // PETSc's partition of the box into cells no narrower than `min_width`, so that each rank's box
  // is at least that wide: the halo of ghosts then comes from the adjacent ranks alone.
  static Decomposition with_min_width(MPI_Comm comm, const Domain& domain, double min_width,
                                      const std::array<int, 3>& layout = {0, 0, 0});

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  const Domain& domain() const { return domain_; }
  bool split(int axis) const { return dims_[axis] > 1; }
  bool distributed() const { return size_ > 1; }
  const std::array<int, 3>& dims() const { return dims_; }
  const std::array<int, 3>& coords() const { return coords_; }
  const std::array<std::vector<double>, 3>& cuts() const { return cuts_; }
  // This rank's box.
  double lower(int axis) const { return cuts_[axis][coords_[axis]]; }
  double upper(int axis) const { return cuts_[axis][coords_[axis] + 1]; }
  // The narrowest rank box along the split axes (infinite when nothing is split).
  double narrowest() const;

  // Along `axis`, the index of the slab holding coordinate x (clamped to the box).
  int slab(int axis, double x) const;
  int rank_of(const Vec3& x) const;
  bool owns(const Vec3& x) const { return rank_of(x) == rank_; }
  // The rank next to this one along `axis` on `side` (-1 below, +1 above); -1 where there is none
  // (a non-periodic end).
  int neighbour(int axis, int side) const;
  // Crossing to that neighbour through a periodic end shifts a position by this much.
  double periodic_shift(int axis, int side) const;
  // The box the neighbour search covers: this rank's box widened by `halo` along split axes (not
  // periodic there: ghosts carry their periodic images), the whole box along the others.
  Domain search_domain(double halo) const;

 private:
  int rank_at(const std::array<int, 3>& c) const {
    return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
  }
  MPI_Comm comm_ = MPI_COMM_SELF;
  int rank_ = 0, size_ = 1;
  Domain domain_;
  std::array<int, 3> dims_{1, 1, 1}, coords_{0, 0, 0};
  std::array<std::vector<double>, 3> cuts_;
};

}  // namespace shapeflow::dem

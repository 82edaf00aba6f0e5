#pragma once
// A direct solver of the pressure equation for grids with two periodic, uniform directions (a
// channel: x and z) and any third one (walls, stretching): real FFTs (FFTW's half-complex
// transforms) along the two periodic directions diagonalise the operator, leaving one
// tridiagonal system along the third direction per pair of wavenumbers (Schumann & Sweet 1988;
// CaNS, Costa 2018). The system solved is the assembled matrix's to rounding: its eigenvalues
// along a periodic direction are (4/h^2) sin^2(pi k / n), and the tridiagonal rows are read from
// the same Laplacian rows. Data move between the grid's decomposition, slabs along the third
// direction (for the FFTs) and slabs along a periodic direction (for the lines) by PETSc
// scatters, so any number of ranks works.
#include <petscvec.h>

#include <array>
#include <vector>

#include "core/runtime/petsc_handles.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

class FftPoisson {
 public:
  // The direction of the lines (the one that is not periodic and uniform), or -1 when the grid
  // is not of this kind.
  static int line_direction(const StaggeredGrid& grid);

  explicit FftPoisson(const StaggeredGrid& grid);
  ~FftPoisson();
  FftPoisson(const FftPoisson&) = delete;
  FftPoisson& operator=(const FftPoisson&) = delete;

  // Solves A phi = b for the assembled pressure matrix A (b with its mean removed); phi has zero
  // mean. Collective.
  void solve(Vec b, Vec phi);

 private:
  void transform(std::vector<double>& planes, bool forward) const;
  void solve_lines(std::vector<double>& lines) const;

  const StaggeredGrid& grid_;
  int q_ = 1, p1_ = 0, p2_ = 2;  // the line direction and the two periodic ones (p1 fastest)
  int nq_ = 0, n1_ = 0, n2_ = 0;
  std::array<int, 2> q_range_{}, p2_range_{};  // this rank's slab in each layout
  PetscVecHandle planes_, lines_;              // the two layouts
  VecScatter grid_to_planes_ = nullptr, planes_to_lines_ = nullptr;
  std::vector<double> eigen1_, eigen2_;  // per half-complex index along p1 and p2
  std::vector<double> lower_, upper_;    // the line operator per unit volume, per q index
  std::vector<double> volume_;           // cell volume per q index (the others are uniform)
  void* plan_forward_ = nullptr;
  void* plan_backward_ = nullptr;
};

}  // namespace shapeflow::flow

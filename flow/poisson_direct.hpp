#pragma once
// A direct solver of the pressure equation on any grid with a direction that is not periodic
// (the lines), by diagonalising the operator along the two other directions (Schumann & Sweet
// 1988; CaNS, Costa 2018; the fast diagonalisation of Lynch, Rice & Thomas 1964 where a direction
// is stretched). The pressure's finite-volume Laplacian is separable: per unit volume it is the
// sum of one tridiagonal operator per direction, each depending on its own index only. Along a
// periodic, uniform direction real FFTs (FFTW's half-complex transforms) diagonalise it, with
// eigenvalues (4/h^2) sin^2(pi k / n); along any other its eigenvectors do, as dense matrices
// (the generalised symmetric problem S v = lambda W v, W the cell widths), applied as matrix
// products. One tridiagonal system along the lines remains per pair of modes. The system solved
// is the assembled matrix's to rounding: every table is read from the same Laplacian rows, and
// the construction checks that every owned row is the sum of the tables. Data move between the
// grid's decomposition, slabs along the lines (for the transforms) and slabs along a transformed
// direction (for the lines) by PETSc scatters, so any number of ranks works.
#include <petscvec.h>

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "core/runtime/petsc_handles.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

class DirectPoisson {
 public:
  // The direction of the lines, or -1 when the solver does not apply (every direction periodic,
  // or more dense transforms than max_dense_modes cells along them would cost: -1 for no
  // limit). The lines run along the non-periodic direction with the most cells, unless a
  // periodic, uniform direction would then need a dense transform.
  static int line_direction(const StaggeredGrid& grid, int max_dense_modes = -1);

  // The largest sum of the dense transforms' sizes the automatic choice takes: their cost per
  // cell grows with it (2 (n1 + n2) multiply-adds each way) where a multigrid cycle's does not.
  static constexpr int automatic_dense_limit = 600;

  explicit DirectPoisson(const StaggeredGrid& grid);
  ~DirectPoisson();
  DirectPoisson(const DirectPoisson&) = delete;
  DirectPoisson& operator=(const DirectPoisson&) = delete;

  // Solves A phi = b for the assembled pressure matrix A (b with its mean removed); phi has zero
  // mean. Collective.
  void solve(Vec b, Vec phi);

 private:
  // One diagonalised direction: FFTs or a dense eigenvector basis.
  struct Modes {
    int direction = 0, n = 0;
    bool fft = false;
    std::vector<double> eigenvalues;    // per mode (half-complex index for FFTs), ascending
    Eigen::MatrixXd forward, backward;  // dense: the modal coefficients of a line, and back
    void* plan_forward = nullptr;       // FFT: plans over the local planes
    void* plan_backward = nullptr;
    double scale = 1;  // FFTW's transforms are unnormalised
  };
  struct Tridiagonal {
    std::vector<double> lower, upper;  // per index along the direction
  };
  static Tridiagonal per_volume_operator(const StaggeredGrid& grid, int direction);
  // fastest: the direction whose lines are contiguous in the planes (p1).
  void build_modes(Modes& modes, int direction, bool fastest, int planes);
  void check_separable() const;
  void transform(double* planes, bool forward);

  const StaggeredGrid& grid_;
  int q_ = 1, nq_ = 0;  // the line direction
  Modes m1_, m2_;       // the two diagonalised directions (m1 fastest in the planes)
  std::array<int, 2> q_range_{}, p2_range_{};  // this rank's slab in each layout
  PetscVecHandle planes_, lines_;              // the two layouts
  VecScatter grid_to_planes_ = nullptr, planes_to_lines_ = nullptr;
  std::array<Tridiagonal, 3> tables_;          // the operator per unit volume, per direction
  std::array<std::vector<double>, 3> widths_;  // cell widths per direction (volume = product)
  std::vector<double> buffer_;                 // for the dense products
};

}  // namespace shapeflow::flow

#pragma once
// A direct solver of the flow's two implicit systems on any grid with a direction that is not
// periodic: the pressure equation -L phi = b and the Crank-Nicolson momentum equation
// (V/dt - nu/2 L) u = b of one velocity component (Schumann & Sweet 1988; CaNS, Costa 2018; the
// fast diagonalisation of Lynch, Rice & Thomas 1964 where a direction is stretched). Both are
// (shift V - scale L) x = b with L the component's finite-volume Laplacian (flow/laplacian.hpp),
// which is separable on a tensor grid: per unit volume it is the sum of one tridiagonal operator
// per direction, each depending on its own index only. Along a periodic, uniform direction real
// FFTs (FFTW's half-complex transforms) diagonalise it, with eigenvalues (4/h^2) sin^2(pi k / n);
// along any other its eigenvectors do, as dense matrices (the operator made symmetric by a
// diagonal similarity: the cell widths' roots, or the one a wall's one-sided closure needs),
// applied as matrix products. One tridiagonal system along the lines remains per pair of modes;
// for a velocity component across a side the lines run along the component, so that the
// boundary faces (prescribed: shift V u = b) are rows of the lines. The system solved is the
// assembled matrix's to rounding: every table is read from the same Laplacian rows, and the
// construction checks that every owned row is the sum of the tables. Data move between the
// grid's decomposition, slabs along the lines (for the transforms) and slabs along a transformed
// direction (for the lines) by PETSc scatters, so any number of ranks works.
#include <petscvec.h>

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "core/runtime/petsc_handles.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

class DirectSolver {
 public:
  // The direction of the lines for `component` (a velocity component or `pressure`), or -1 when
  // the solver does not apply (every direction periodic, or more dense transforms than
  // max_dense_modes cells along them would cost: -1 for no limit). A velocity component whose
  // own direction is not periodic takes its lines along it; otherwise the lines run along the
  // non-periodic direction with the fewest dense transforms, then the most cells.
  static int line_direction(const StaggeredGrid& grid, int component, int max_dense_modes = -1);

  // The largest sum of the dense transforms' sizes the automatic choice takes: their cost per
  // cell grows with it (2 (n1 + n2) multiply-adds each way) where a multigrid cycle's does not.
  static constexpr int automatic_dense_limit = 600;

  // The pressure's: shift 0, scale 1 (-L, whose constants are its null space: the solution has
  // zero mean and b must sum to zero). A velocity component's: shift 1/dt, scale nu/2.
  DirectSolver(const StaggeredGrid& grid, int component, double shift, double scale);
  ~DirectSolver();
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  // Solves (shift V - scale L) x = b. Collective.
  void solve(Vec b, Vec x);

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
  // -L per unit volume along one direction: the weights to the two neighbours that are unknowns
  // (0 beyond a side or towards a prescribed value) and the centre's share from this direction.
  struct Tridiagonal {
    std::vector<double> lower, diagonal, upper;  // per index along the direction
  };
  Tridiagonal per_volume_operator(int direction) const;
  // fastest: the direction whose lines are contiguous in the planes (p1).
  void build_modes(Modes& modes, int direction, bool fastest, int planes);
  void check_separable() const;
  void transform(double* planes, bool forward);
  bool prescribed(int index_along_lines) const;  // a boundary face of the component

  const StaggeredGrid& grid_;
  int component_;
  double shift_, scale_;
  int q_ = 1, nq_ = 0;  // the line direction
  Modes m1_, m2_;       // the two diagonalised directions (m1 fastest in the planes)
  std::array<int, 2> q_range_{}, p2_range_{};  // this rank's slab in each layout
  PetscVecHandle planes_, lines_;              // the two layouts
  VecScatter grid_to_planes_ = nullptr, planes_to_lines_ = nullptr;
  std::array<Tridiagonal, 3> tables_;  // the operator per unit volume, per direction
  struct LineRows {
    std::vector<double> lower, diagonal, modes, upper;  // per index along the lines
  } line_rows_;
  std::array<std::vector<double>, 3> widths_;  // control widths per direction (volume = product)
  std::vector<double> buffer_;                 // for the dense products
};

}  // namespace shapeflow::flow

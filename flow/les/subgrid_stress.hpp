#pragma once
// The divergence of the sub-grid stress, volume weighted like the convective term: for the
// control volume V of component c,
//   D_c = integral_V div(2 nu_SGS S_c.) dV = sum over its faces of A_f (2 nu_SGS S_cd)_f,
// with S_cc at the cell centres (the faces along c) and S_cd (d != c) on the cell edges between
// the c- and d-faces, nu_SGS there the mean of the four cells around the edge. The eddy viscosity
// is a local copy with ghosts (zero beyond the non-periodic sides).
#include <array>
#include <vector>

#include "flow/convection.hpp"

namespace shapeflow::flow {

double subgrid_stress_divergence_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& n,
                                    const VelocityView& u, const LocalField& eddy_viscosity);

// The same divergence from stresses tabulated once per step over this rank's cells and one layer
// around them: the normal stresses at the cell centres (each shared by two unknowns) and the shear
// stresses S_cd = S_dc at the edges (each shared by four: two of component c, two of d), so that
// each is computed once instead of two or four times. Equal to subgrid_stress_divergence_at to
// rounding (the order of the four-cell mean of nu_SGS differs for one of the two components).
class SubgridStress {
 public:
  void tabulate(const StaggeredGrid& grid, const VelocityView& u, const LocalField& eddy_viscosity);
  double divergence_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& n) const;

 private:
  std::size_t index(const std::array<int, 3>& m) const {
    return (std::size_t(m[2] - begin_[2]) * std::size_t(size_[1]) + std::size_t(m[1] - begin_[1])) *
               std::size_t(size_[0]) +
           std::size_t(m[0] - begin_[0]);
  }
  std::array<int, 3> begin_{}, size_{};
  std::array<std::vector<double>, 3> normal_;  // 2 nu S_cc at the cell centres
  std::array<std::vector<double>, 3> shear_;   // 2 nu S_cd at the edges, pairs (0,1) (0,2) (1,2)
};

}  // namespace shapeflow::flow

#pragma once
// The divergence of the sub-grid stress, volume weighted like the convective term: for the
// control volume V of component c,
//   D_c = integral_V div(2 nu_SGS S_c.) dV = sum over its faces of A_f (2 nu_SGS S_cd)_f,
// with S_cc at the cell centres (the faces along c) and S_cd (d != c) on the cell edges between
// the c- and d-faces, nu_SGS there the mean of the four cells around the edge. The eddy viscosity
// is a local copy with ghosts (zero beyond the non-periodic sides).
#include "flow/convection.hpp"

namespace shapeflow::flow {

double subgrid_stress_divergence_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& n,
                                    const VelocityView& u, const LocalField& eddy_viscosity);

}  // namespace shapeflow::flow

#pragma once
// The convective term in divergence form, volume weighted: for the control volume V of
// component c,
//   N_c = integral_V div(u u_c) dV = sum over its faces of A_f (u . n)_f (u_c)_f,
// with second-order central values on the faces: along c the transporting and transported values
// are the mean of the two neighbouring unknowns (the face is the cell centre midway between
// them); across, the transporting velocity u_d is interpolated linearly along c to the face and
// u_c linearly along d. On a non-periodic side the boundary ghosts hold the side's value, which
// the interpolation then returns exactly. On a uniform grid this is the energy-conserving
// scheme of Harlow & Welch (1965) / Morinishi et al. (1998, the divergence form).
//
// `upwinding` gamma in [0, 1] blends the transported value on each face towards the upwind node,
//   (u_c)_f = (1 - gamma) central + gamma upwind,
// which adds the numerical viscosity gamma |u . n| h / 2 (first-order upwind at gamma = 1, as
// MFiX's default): for coarse grids at high cell Reynolds numbers (a fluidized bed's gas, where
// the central scheme with AB2 lets the shortest waves grow), at the cost of first order.
#include <array>

#include "flow/field_access.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

using VelocityView = std::array<const LocalField*, 3>;

double convection_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& index,
                     const VelocityView& u, double upwinding = 0);

}  // namespace shapeflow::flow

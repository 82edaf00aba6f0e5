#pragma once
// The finite-volume Laplacian of one staggered component (or of the pressure), row by row, volume
// weighted: for the control volume V of an unknown,
//   integral_V lap(u) dV = sum over its faces of A_f (u_nb - u_P) / |x_nb - x_P|.
// On a side where a tangential velocity takes a Dirichlet value u_b (wall, inflow) the face flux
// uses the quadratic through u_b, u_0 and u_1 (the one-sided second-order gradient), so that a
// parabolic profile is represented exactly (Poiseuille); on slip and outflow sides, and for the
// pressure on every non-periodic side, the face flux vanishes. Entries marked known refer to
// prescribed values (boundary faces and the boundary ghosts): they are not unknowns of a solve.
// The same rows build the implicit viscous matrix and evaluate the explicit term, so both are one
// operator.
#include <array>

#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

struct StencilEntry {
  std::array<int, 3> offset{};
  double weight = 0;
  bool known = false;
};

struct StencilRow {
  std::array<StencilEntry, 10> entries{};
  int size = 0;
  double volume = 0;  // of the control volume
  // The centre weight's share from each direction's two faces (their sum is the centre entry):
  // what the direct solver needs to read a row as a sum of one-dimensional operators.
  std::array<double, 3> centre_along{};
  void add(const std::array<int, 3>& offset, double weight, bool known = false);
};

StencilRow laplacian_row(const StaggeredGrid& grid, int component, const std::array<int, 3>& index);

}  // namespace shapeflow::flow

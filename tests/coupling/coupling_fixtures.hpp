#pragma once
// Helpers shared by the coupling tests.
#include "core/math.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling::test {

// Whether x lies in this rank's cells (every rank draws the same particles and adds its own).
inline bool in_my_cells(const flow::StaggeredGrid& grid, const Vec3& x) {
  bool mine = true;
  for (int d = 0; d < 3; ++d)
    mine &= x(d) >= grid.axis(d).face(grid.owned().begin[d]) &&
            x(d) < grid.axis(d).face(grid.owned().end[d]);
  return mine;
}

}  // namespace shapeflow::coupling::test

#pragma once
// Loops and index helpers shared by the flow solver's files.
#include <array>

#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

inline std::array<int, 3> shifted(std::array<int, 3> n, int d, int by) {
  n[d] += by;
  return n;
}

// Calls f(index) for every owned cell index.
template <class F>
void for_owned(const StaggeredGrid& grid, F&& f) {
  const IndexRange& o = grid.owned();
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i) f(std::array<int, 3>{i, j, k});
}

}  // namespace shapeflow::flow

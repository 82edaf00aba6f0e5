#pragma once
// The gas inflow through a fluidized bed's distributor plate at z = 0. A real plate is never
// exactly uniform: its holes and their blockages give each patch its own flow. An exactly uniform
// inflow leaves nothing but the particles to break the symmetry across the width, a suspect for
// the gas layers the bed grows instead of bubbles; at 10% the pattern leaves them as flat
// (studies/fluidized-bed/investigations.md, "The other suspects, and a second realisation").
//
// The pattern: one relative deviation z_ij per gas cell (i, j) of the plate, drawn uniform and
// then shifted and scaled to zero area-weighted mean and unit area-weighted root mean square, so
//   w(x, y) = U (1 + a z_ij)
// passes exactly the superficial flux U A and deviates from U by a U in the root mean square.
// The values come from a seeded std::mt19937_64 in the cells' global order, so every rank and
// every decomposition sees the same plate.
#include <cstdint>
#include <vector>

#include "flow/axis.hpp"
#include "flow/boundary.hpp"

namespace shapeflow::coupling {

class DistributorPattern {
 public:
  // a (`nonuniformity`) from 0 (exactly uniform) to 0.5. Scaling a few draws to unit spread
  // can take one |z| past the uniform law's sqrt(3); a pattern that would leave a cell below
  // 10% of U is refused (a smaller a or another seed), never clipped, which would move the flux.
  DistributorPattern(flow::Axis x, flow::Axis y, double velocity, double nonuniformity,
                     std::uint64_t seed);

  double velocity_at(double x, double y) const;  // clamped to the plate outside it
  double relative_deviation(int i, int j) const { return z_[index(i, j)]; }
  // The inflow side condition: the mean velocity with the pattern as its profile.
  flow::BoundaryCondition inflow() const;

 private:
  std::size_t index(int i, int j) const { return std::size_t(j) * x_.cells() + std::size_t(i); }
  int cell_of(const flow::Axis& axis, double position) const;

  flow::Axis x_, y_;
  double velocity_, nonuniformity_;
  std::vector<double> z_;
};

}  // namespace shapeflow::coupling

#pragma once
// Interpolation of a staggered-grid field to a point (a particle), one scheme per class, chosen by
// name: the weights of a tensor-product stencil of each velocity component's own nodes (faces
// along the component, cell centres across it). The same weights spread a particle's momentum
// source back to the grid (two-way coupling), so interpolation and spreading are adjoint.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "flow/field_access.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling {

// Per direction: the first node index and up to three weights, w(a, b, c) = wx[a] wy[b] wz[c].
struct Stencil {
  std::array<int, 3> first{};
  std::array<int, 3> count{};
  std::array<std::array<double, 3>, 3> weight{};

  template <class F>  // f(i, j, k, w)
  void for_each(F&& f) const {
    for (int c = 0; c < count[2]; ++c)
      for (int b = 0; b < count[1]; ++b)
        for (int a = 0; a < count[0]; ++a)
          f(first[0] + a, first[1] + b, first[2] + c, weight[0][a] * weight[1][b] * weight[2][c]);
  }
};

// Along one direction: the first node, the number of nodes, their weights for the value and for
// the derivative along that direction.
struct AxisWeights {
  int first = 0, count = 0;
  std::array<double, 3> value{}, derivative{};
};

// The weights of the three velocity components and of cell-centred fields (index
// flow::pressure) at one point, per direction: [component][direction].
using ComponentWeights = std::array<std::array<AxisWeights, 3>, 4>;

class Interpolation {
 public:
  virtual ~Interpolation() = default;
  virtual std::string name() const = 0;
  // Along d, the weights of component c's nodes (c = 0, 1, 2, or flow::pressure for cell-centred
  // fields) at coordinate x (inside this rank's cells, brought into a periodic box).
  virtual AxisWeights axis_weights(const flow::StaggeredGrid& grid, int c, int d,
                                   double x) const = 0;

  // The value's stencil at x (which must lie in this rank's cells: its stencil then lies in the
  // ghosted range), and that of the derivative along `direction` (the scheme's polynomial
  // differentiated: one order less accurate than the value).
  Stencil stencil(const flow::StaggeredGrid& grid, int c, const Vec3& x) const;
  Stencil gradient_stencil(const flow::StaggeredGrid& grid, int c, const Vec3& x,
                           int direction) const;
  // The three directions' weights at x once, for a value and its derivatives from one search.
  std::array<AxisWeights, 3> weights(const flow::StaggeredGrid& grid, int c, const Vec3& x) const;
  // All four at x: along each direction the faces' weights (the normal component's) and the
  // centres' (the others' and the cell-centred fields'), two searches instead of four.
  ComponentWeights component_weights(const flow::StaggeredGrid& grid, const Vec3& x) const;
  // The stencil of the value (direction -1) or of the derivative along `direction`.
  static Stencil combine(const std::array<AxisWeights, 3>& weights, int direction);
  static double sum(const Stencil& stencil, const flow::LocalField& field);
  double value(const flow::StaggeredGrid& grid, int c, const flow::LocalField& field,
               const Vec3& x) const;
  // d(field)/dx_direction at x.
  double derivative(const flow::StaggeredGrid& grid, int c, const flow::LocalField& field,
                    const Vec3& x, int direction) const;
};

using InterpolationPtr = std::unique_ptr<Interpolation>;
InterpolationPtr make_interpolation(const std::string& name);
std::vector<std::string> interpolation_names();

// Along d, the first and last node of component c that a stencil may use on this rank: its
// ghosted range, and inside a non-periodic side the nodes on the side itself (the boundary face
// of the normal component, the boundary ghost of the tangential ones, which the caller fills with
// the boundary value: flow::NavierStokes::fill_boundary_ghosts).
std::array<int, 2> usable_nodes(const flow::StaggeredGrid& grid, int c, int d);
// Along d, the largest usable node index i of component c with node(c, d, i) <= x, but at most
// the last usable node less one.
int node_below(const flow::StaggeredGrid& grid, int c, int d, double x);
// x moved by whole periods along periodic directions to its image nearest this rank's cells.
Vec3 wrap_into_grid(const flow::StaggeredGrid& grid, Vec3 x);

}  // namespace shapeflow::coupling

#include "coupling/interpolation/interpolation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "coupling/interpolation/trilinear.hpp"
#include "coupling/interpolation/triquadratic.hpp"

namespace shapeflow::coupling {

namespace {
double sum_over(const Stencil& s, const flow::LocalField& field) {
  double sum = 0;
  s.for_each([&](int i, int j, int k, double w) { sum += w * field(i, j, k); });
  return sum;
}
}  // namespace

Stencil Interpolation::stencil(const flow::StaggeredGrid& grid, int c, const Vec3& point) const {
  return gradient_stencil(grid, c, point, -1);
}

Stencil Interpolation::gradient_stencil(const flow::StaggeredGrid& grid, int c, const Vec3& point,
                                        int direction) const {
  const Vec3 x = wrap_into_grid(grid, point);
  Stencil s;
  for (int d = 0; d < 3; ++d) {
    const AxisWeights w = axis_weights(grid, c, d, x(d));
    s.first[d] = w.first;
    s.count[d] = w.count;
    s.weight[d] = d == direction ? w.derivative : w.value;
  }
  return s;
}

double Interpolation::value(const flow::StaggeredGrid& grid, int c, const flow::LocalField& field,
                            const Vec3& x) const {
  return sum_over(stencil(grid, c, x), field);
}

double Interpolation::derivative(const flow::StaggeredGrid& grid, int c,
                                 const flow::LocalField& field, const Vec3& x,
                                 int direction) const {
  return sum_over(gradient_stencil(grid, c, x, direction), field);
}

InterpolationPtr make_interpolation(const std::string& name) {
  if (name == "trilinear") return std::make_unique<TrilinearInterpolation>();
  if (name == "triquadratic") return std::make_unique<TriquadraticInterpolation>();
  throw InputError("unknown interpolation \"" + name + "\" (known: trilinear, triquadratic)");
}

std::vector<std::string> interpolation_names() {
  return {"trilinear", "triquadratic"};
}

Vec3 wrap_into_grid(const flow::StaggeredGrid& grid, Vec3 x) {
  for (int d = 0; d < 3; ++d)
    if (grid.periodic(d)) {
      // The image nearest the middle of this rank's cells: a particle that has just crossed the
      // period (owned here until the next migration) is found beside them.
      const flow::Axis& a = grid.axis(d);
      const double middle = 0.5 * (a.face(grid.owned().begin[d]) + a.face(grid.owned().end[d]));
      x(d) -= a.length() * std::round((x(d) - middle) / a.length());
    }
  return x;
}

std::array<int, 2> usable_nodes(const flow::StaggeredGrid& grid, int c, int d) {
  int first = grid.ghosted().begin[d], last = grid.ghosted().end[d] - 1;
  if (!grid.periodic(d)) {
    const bool normal = c == d;
    first = std::max(first, normal ? 0 : -1);
    last = std::min(last, grid.cells(d));
  }
  return {first, last};
}

int node_below(const flow::StaggeredGrid& grid, int c, int d, double x) {
  auto [low, high] = usable_nodes(grid, c, d);
  if (x < grid.node(c, d, low) || x > grid.node(c, d, high))
    throw Error(fmt::format("interpolation: x_{} = {:.6g} lies outside this rank's nodes", d, x));
  // Bisection: the nodes increase with the index.
  while (high - low > 1) {
    const int middle = (low + high) / 2;
    (grid.node(c, d, middle) <= x ? low : high) = middle;
  }
  return low;
}

}  // namespace shapeflow::coupling

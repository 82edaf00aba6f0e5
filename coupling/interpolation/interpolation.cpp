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
  return combine(weights(grid, c, point), direction);
}

std::array<AxisWeights, 3> Interpolation::weights(const flow::StaggeredGrid& grid, int c,
                                                  const Vec3& point) const {
  const Vec3 x = wrap_into_grid(grid, point);
  return {axis_weights(grid, c, 0, x(0)), axis_weights(grid, c, 1, x(1)),
          axis_weights(grid, c, 2, x(2))};
}

ComponentWeights Interpolation::component_weights(const flow::StaggeredGrid& grid,
                                                  const Vec3& point) const {
  // A scheme's weights depend on the component only through whether it is normal to the
  // direction (its nodes then the faces, flow::StaggeredGrid::node and usable_nodes).
  const Vec3 x = wrap_into_grid(grid, point);
  ComponentWeights w;
  for (int d = 0; d < 3; ++d) {
    const AxisWeights face = axis_weights(grid, d, d, x(d));
    const AxisWeights centre = axis_weights(grid, flow::pressure, d, x(d));
    for (int c = 0; c < 4; ++c) w[std::size_t(c)][std::size_t(d)] = c == d ? face : centre;
  }
  return w;
}

Stencil Interpolation::combine(const std::array<AxisWeights, 3>& w, int direction) {
  Stencil s;
  for (int d = 0; d < 3; ++d) {
    s.first[d] = w[std::size_t(d)].first;
    s.count[d] = w[std::size_t(d)].count;
    s.weight[d] = d == direction ? w[std::size_t(d)].derivative : w[std::size_t(d)].value;
  }
  return s;
}

double Interpolation::sum(const Stencil& s, const flow::LocalField& field) {
  return sum_over(s, field);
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
  const double first = grid.node(c, d, low), last = grid.node(c, d, high);
  if (x < first || x > last)
    throw Error(fmt::format("interpolation: x_{} = {:.6g} lies outside this rank's nodes", d, x));
  // The index a uniform axis would give, then a few steps to the bracketing pair (a uniform or
  // gently stretched axis needs none or one); bisection where that does not reach it.
  int i = std::clamp(low + int((x - first) / (last - first) * (high - low)), low, high - 1);
  for (int walk = 0; walk < 4; ++walk) {
    if (i > low && grid.node(c, d, i) > x)
      --i;
    else if (i + 1 < high && grid.node(c, d, i + 1) <= x)
      ++i;
    else
      return i;
  }
  // Bisection: the nodes increase with the index.
  while (high - low > 1) {
    const int middle = (low + high) / 2;
    (grid.node(c, d, middle) <= x ? low : high) = middle;
  }
  return low;
}

}  // namespace shapeflow::coupling

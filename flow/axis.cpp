#include "flow/axis.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace shapeflow::flow {

Axis::Axis(std::vector<double> faces, bool periodic)
    : faces_(std::move(faces)), periodic_(periodic) {
  if (faces_.size() < 2) throw Error("a grid axis needs at least one cell");
  for (std::size_t i = 1; i < faces_.size(); ++i)
    if (!(faces_[i] > faces_[i - 1])) throw Error("grid faces must increase");
  if (periodic_ && std::abs(width(0) / width(cells() - 1) - 1) > 1e-6)
    throw Error("a periodic axis needs equal first and last cells");
}

Axis Axis::uniform(double lower, double upper, int cells, bool periodic) {
  if (cells < 1 || !(upper > lower))
    throw Error("a uniform axis needs cells >= 1 and upper > lower");
  std::vector<double> f(cells + 1);
  for (int i = 0; i <= cells; ++i) f[i] = lower + (upper - lower) * i / cells;
  f.back() = upper;
  return Axis(std::move(f), periodic);
}

Axis Axis::wall_refined(double lower, double upper, int cells, double beta) {
  if (cells < 2 || !(upper > lower) || !(beta > 0))
    throw Error("a wall-refined axis needs cells >= 2, upper > lower and beta > 0");
  std::vector<double> f(cells + 1);
  for (int i = 0; i <= cells; ++i)
    f[i] = lower +
           0.5 * (upper - lower) * (1 + std::tanh(beta * (2.0 * i / cells - 1)) / std::tanh(beta));
  f.front() = lower;
  f.back() = upper;
  return Axis(std::move(f));
}

namespace {
// Widths h r, h r^2, ..., h r^m covering `span` exactly: m is the fewest cells that reach it at
// the largest ratio, and r <= ratio is then found by bisection, so that the growth stays smooth
// up to the last cell.
std::vector<double> growing_widths(double span, double h, double ratio) {
  std::vector<double> w;
  if (span <= 0) return w;
  auto covered = [&](double r, int m) {
    double sum = 0, width = h;
    for (int k = 0; k < m; ++k) sum += (width *= r);
    return sum;
  };
  int m = 1;
  while (covered(ratio, m) < span) ++m;
  double lo = 1e-3, hi = ratio;  // covered(r, m) grows with r
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (covered(mid, m) < span ? lo : hi) = mid;
  }
  double width = h;
  for (int k = 0; k < m; ++k) w.push_back(width *= hi);
  double sum = 0;
  for (double x : w) sum += x;
  w.back() += span - sum;  // rounding
  return w;
}
}  // namespace

Axis Axis::stretched(double lower, double upper, double block_lower, double block_upper, double h,
                     double ratio) {
  if (!(lower <= block_lower && block_lower < block_upper && block_upper <= upper) || !(h > 0) ||
      !(ratio >= 1))
    throw Error(
        "a stretched axis needs lower <= block_lower < block_upper <= upper, h > 0 and "
        "ratio >= 1");
  const int block = std::max(1, int(std::lround((block_upper - block_lower) / h)));
  const double hb = (block_upper - block_lower) / block;
  std::vector<double> f;
  const auto below = growing_widths(block_lower - lower, hb, ratio);
  double x = block_lower;
  f.push_back(x);
  for (double w : below) f.push_back(x -= w);
  std::reverse(f.begin(), f.end());
  f.front() = lower;
  for (int i = 1; i <= block; ++i) f.push_back(block_lower + hb * i);
  x = block_upper;
  for (double w : growing_widths(upper - block_upper, hb, ratio)) f.push_back(x += w);
  f.back() = upper;
  return Axis(std::move(f), false);
}

double Axis::width_wrapped(int i) const {
  const int n = cells();
  if (i >= 0 && i < n) return width(i);
  if (!periodic_) return width(std::clamp(i, 0, n - 1));  // mirrored ghost cells
  return width(((i % n) + n) % n);
}

double Axis::centre_wrapped(int i) const {
  const int n = cells();
  if (i >= 0 && i < n) return centre(i);
  if (!periodic_) {
    // Ghost cells mirrored about the boundary face; those beyond the mirror of the whole axis
    // (a short axis: the grid tabulates four ghosts) continue at the last mirrored width.
    if (i < 0) {
      const int m = -i - 1, k = std::min(m, n - 1);
      return lower() - (centre(k) - lower()) - (m - k) * width(n - 1);
    }
    const int m = 2 * n - 1 - i, k = std::max(m, 0);
    return upper() + (upper() - centre(k)) + (k - m) * width(0);
  }
  const int wraps = int(std::floor(double(i) / n));
  return centre(i - wraps * n) + wraps * length();
}

double Axis::largest_growth() const {
  double g = 1;
  for (int i = 1; i < cells(); ++i)
    g = std::max({g, width(i) / width(i - 1), width(i - 1) / width(i)});
  return g;
}

double Axis::smallest_width() const {
  double w = width(0);
  for (int i = 1; i < cells(); ++i) w = std::min(w, width(i));
  return w;
}

double Axis::largest_width() const {
  double w = width(0);
  for (int i = 1; i < cells(); ++i) w = std::max(w, width(i));
  return w;
}

}  // namespace shapeflow::flow

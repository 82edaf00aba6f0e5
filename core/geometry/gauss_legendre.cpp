#include "core/geometry/gauss_legendre.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace shapeflow {

namespace {
// Nodes are the roots of P_n, found by Newton's method from Chebyshev-like guesses; the weights are
// 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz & Stegun 25.4.29).
QuadratureRule make_rule(int n) {
  QuadratureRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}
}  // namespace

const QuadratureRule& gauss_legendre(int points) {
  static std::map<int, QuadratureRule> rules;
  static std::mutex guard;
  std::lock_guard lock(guard);
  auto it = rules.find(points);
  if (it == rules.end()) it = rules.emplace(points, make_rule(points)).first;
  return it->second;
}

double integrate(const std::function<double(double)>& f, double a, double b, int panels,
                 int points) {
  const auto& rule = gauss_legendre(points);
  const double width = (b - a) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width, half = 0.5 * width;
    for (int i = 0; i < points; ++i) sum += rule.weights[i] * half * f(mid + half * rule.nodes[i]);
  }
  return sum;
}

}  // namespace shapeflow

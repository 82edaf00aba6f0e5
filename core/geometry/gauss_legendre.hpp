#pragma once
// Gauss-Legendre quadrature on [a, b], exact for polynomials of degree 2n - 1.
#include <functional>
#include <vector>

namespace shapeflow {

struct QuadratureRule {
  std::vector<double> nodes;    // on [-1, 1]
  std::vector<double> weights;  // summing to 2
};

const QuadratureRule& gauss_legendre(int points);

// Composite rule: `panels` equal panels of the `points`-point rule.
double integrate(const std::function<double(double)>& f, double a, double b, int panels = 8,
                 int points = 16);

}  // namespace shapeflow

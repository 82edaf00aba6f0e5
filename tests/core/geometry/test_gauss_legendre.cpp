#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/gauss_legendre.hpp"

namespace shapeflow {
namespace {

TEST(GaussLegendre, ExactForPolynomialsOfDegree2nMinus1) {
  for (int n : {2, 5, 16, 20}) {
    const auto& rule = gauss_legendre(n);
    double weights = 0;
    for (double w : rule.weights) weights += w;
    EXPECT_NEAR(weights, 2.0, 1e-14);
    // The integral of x^k over [0, 1] is 1 / (k + 1).
    for (int k = 0; k <= 2 * n - 1; ++k)
      EXPECT_NEAR(integrate([k](double x) { return std::pow(x, k); }, 0, 1, 1, n), 1.0 / (k + 1),
                  1e-14)
          << n << " points, degree " << k;
  }
}

TEST(GaussLegendre, CompositeRuleOnASmoothFunction) {
  EXPECT_NEAR(integrate([](double x) { return std::exp(std::sin(x)); }, 0, 2 * M_PI),
              2 * M_PI * std::cyl_bessel_i(0.0, 1.0), 1e-13);  // Abramowitz & Stegun 9.6.19
}

}  // namespace
}  // namespace shapeflow

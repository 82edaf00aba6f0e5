#include "correlations/voidage/di_felice_1994.hpp"

#include <algorithm>
#include <cmath>

namespace shapeflow::correlations {

double di_felice_exponent(double re) {
  const double x = 1.5 - std::log10(std::max(re, 1e-300));
  return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

// C_D0 Re / 24 = (0.63 sqrt(Re) + 4.8)^2 / 24: finite as Re -> 0 (the Stokes limit is 0.96).
double DiFelice1994::isolated_drag(double re) const {
  const double root = 0.63 * std::sqrt(re) + 4.8;
  return root * root / 24;
}

double DiFelice1994::normalised_drag(double voidage, double re) const {
  return isolated_drag(re) * std::pow(voidage, -di_felice_exponent(re));
}

}  // namespace shapeflow::correlations

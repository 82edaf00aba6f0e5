#include "correlations/voidage/beetstra_2007.hpp"

#include <cmath>

namespace shapeflow::correlations {

double Beetstra2007::normalised_drag(double voidage, double re) const {
  const double eps = voidage, phi = 1 - voidage;
  const double viscous = 10 * phi / (eps * eps) + eps * eps * (1 + 1.5 * std::sqrt(phi));
  if (re <= 0) return viscous;
  const double inertial = 0.413 * re / (24 * eps * eps) *
                          (1 / eps + 3 * phi * eps + 8.4 * std::pow(re, -0.343)) /
                          (1 + std::pow(10.0, 3 * phi) * std::pow(re, -0.5 * (1 + 4 * phi)));
  return viscous + inertial;
}

}  // namespace shapeflow::correlations

#include "correlations/voidage/tenneti_2011.hpp"

#include <cmath>

namespace shapeflow::correlations {

double Tenneti2011::normalised_drag(double voidage, double re) const {
  const double eps = voidage, phi = 1 - voidage;
  const double eps3 = eps * eps * eps, phi3 = phi * phi * phi;
  const double isolated = 1 + 0.15 * std::pow(re, 0.687);
  const double crowding = 5.81 * phi / eps3 + 0.48 * std::cbrt(phi) / (eps3 * eps);
  const double inertial = phi3 * re * (0.95 + 0.61 * phi3 / (eps * eps));
  return eps * (isolated / eps3 + crowding + inertial);
}

}  // namespace shapeflow::correlations

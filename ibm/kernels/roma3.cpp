#include "ibm/kernels/roma3.hpp"

#include <cmath>

namespace shapeflow::ibm {

double Roma3::operator()(double r) const {
  const double a = std::abs(r);
  if (a <= 0.5) return (1 + std::sqrt(1 - 3 * a * a)) / 3;
  if (a < 1.5) return (5 - 3 * a - std::sqrt(std::max(0.0, 1 - 3 * (1 - a) * (1 - a)))) / 6;
  return 0;
}

}  // namespace shapeflow::ibm

#include "ibm/kernels/peskin4.hpp"

#include <cmath>

namespace shapeflow::ibm {

double Peskin4::operator()(double r) const {
  const double a = std::abs(r);
  if (a <= 1) return (3 - 2 * a + std::sqrt(1 + 4 * a - 4 * a * a)) / 8;
  if (a < 2) return (5 - 2 * a - std::sqrt(std::max(0.0, -7 + 12 * a - 4 * a * a))) / 8;
  return 0;
}

}  // namespace shapeflow::ibm

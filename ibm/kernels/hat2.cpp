#include "ibm/kernels/hat2.hpp"

#include <cmath>

namespace shapeflow::ibm {

double Hat2::operator()(double r) const {
  return std::max(0.0, 1 - std::abs(r));
}

}  // namespace shapeflow::ibm

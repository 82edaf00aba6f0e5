#include "correlations/voidage/ergun_wen_yu.hpp"

#include <cmath>

namespace shapeflow::correlations {

double ErgunWenYu::isolated_drag(double re) const {
  return re < 1000 ? 1 + 0.15 * std::pow(re, 0.687) : 0.44 * re / 24;
}

double ErgunWenYu::normalised_drag(double voidage, double re) const {
  if (voidage < 0.8) return (150 * (1 - voidage) + 1.75 * re) / (18 * voidage * voidage);
  return isolated_drag(re) * std::pow(voidage, -3.65);
}

}  // namespace shapeflow::correlations

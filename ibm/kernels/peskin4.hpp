#pragma once
#include "ibm/kernels/delta_kernel.hpp"

namespace shapeflow::ibm {

// Peskin 2002 (Acta Numerica 11:479, eq 6.27), four points:
//   phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4 r^2)) / 8       for |r| <= 1,
//            (5 - 2|r| - sqrt(-7 + 12|r| - 4 r^2)) / 8     for 1 <= |r| <= 2.
// Besides unit mass and first moment it satisfies sum_j phi(r - j)^2 = 3/8 for every shift.
class Peskin4 final : public DeltaKernel {
 public:
  std::string name() const override { return "peskin4"; }
  double support() const override { return 2.0; }
  double operator()(double r) const override;
};

}  // namespace shapeflow::ibm

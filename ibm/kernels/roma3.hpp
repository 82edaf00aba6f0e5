#pragma once
#include "ibm/kernels/delta_kernel.hpp"

namespace shapeflow::ibm {

// Roma, Peskin & Berger 1999 (J. Comput. Phys. 153:509), three points:
//   phi(r) = (1 + sqrt(1 - 3 r^2)) / 3                     for |r| <= 1/2,
//            (5 - 3|r| - sqrt(1 - 3 (1 - |r|)^2)) / 6      for 1/2 <= |r| <= 3/2.
class Roma3 final : public DeltaKernel {
 public:
  std::string name() const override { return "roma3"; }
  double support() const override { return 1.5; }
  double operator()(double r) const override;
};

}  // namespace shapeflow::ibm

#pragma once
#include "ibm/kernels/delta_kernel.hpp"

namespace shapeflow::ibm {

// The two-point hat, linear interpolation (Peskin 2002, Acta Numerica 11:479, sec. 6):
//   phi(r) = 1 - |r|   for |r| <= 1.
// Unit mass and first moment, the narrowest kernel that has both; not smooth, so a marker moving
// across a cell sees its weights jump in slope (fine for the fixed particles of a campaign).
class Hat2 final : public DeltaKernel {
 public:
  std::string name() const override { return "hat2"; }
  double support() const override { return 1.0; }
  double operator()(double r) const override;
};

}  // namespace shapeflow::ibm

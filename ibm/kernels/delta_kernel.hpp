#pragma once
// Regularised delta kernels of the immersed-boundary method, one class each, chosen by name. A
// kernel phi(r) of the distance in cells; in 3D delta_h(x) = prod_d phi(x_d / h_d) / h_d. All
// kernels here are even, vanish beyond their support, and for every shift satisfy
// sum_j phi(r - j) = 1 (unit mass) and sum_j (r - j) phi(r - j) = 0 (first moment), so that
// interpolation reproduces linear fields and spreading conserves force and torque.
#include <memory>
#include <string>
#include <vector>

namespace shapeflow::ibm {

class DeltaKernel {
 public:
  virtual ~DeltaKernel() = default;
  virtual std::string name() const = 0;
  virtual double support() const = 0;  // phi(r) = 0 for |r| >= support (in cells)
  virtual double operator()(double r) const = 0;
};

using DeltaKernelPtr = std::unique_ptr<DeltaKernel>;

std::vector<std::string> delta_kernel_names();
DeltaKernelPtr make_delta_kernel(const std::string& name);

}  // namespace shapeflow::ibm

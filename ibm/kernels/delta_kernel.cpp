#include "ibm/kernels/delta_kernel.hpp"

#include "core/input/did_you_mean.hpp"
#include "ibm/kernels/hat2.hpp"
#include "ibm/kernels/peskin4.hpp"
#include "ibm/kernels/roma3.hpp"

namespace shapeflow::ibm {

std::vector<std::string> delta_kernel_names() {
  return {"roma3", "peskin4", "hat2"};
}

DeltaKernelPtr make_delta_kernel(const std::string& name) {
  if (name == "roma3") return std::make_unique<Roma3>();
  if (name == "peskin4") return std::make_unique<Peskin4>();
  if (name == "hat2") return std::make_unique<Hat2>();
  throw_unknown_name("delta kernel", name, delta_kernel_names());
}

}  // namespace shapeflow::ibm

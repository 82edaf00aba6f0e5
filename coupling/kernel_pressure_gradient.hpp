#pragma once
// Model A's pressure-gradient force taken through the void fraction's kernel, the conservative
// form (coupling.pressure_force = "kernel"; docs/coupling.md, "A conservative model A"). Each
// particle feels -V_p <grad p>_p, the mean over its kernel (VoidFraction::kernel_mean) of the
// cells' gradients, each cell's the mean of its two faces' along each axis; a non-periodic side
// contributes none, as the gas has no momentum there. Summed over the particles that is
// -sum_c (1 - eps_c) V_c grad p_c = -sum_f (1 - eps_f) V_f grad p_f on a uniform axis (eps_f the
// mean of the face's two cells, as the gas's momentum source takes it), so that with the gas's
// -eps_f V_f grad p_f on the inner faces the two phases together feel -sum_f V_f grad p_f: the
// whole pressure drop, exactly. The gradient interpolated at the particles' centres
// (coupling/grid_fluid.hpp) meets the gas only where the voidage is uniform.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "coupling/void_fraction.hpp"
#include "flow/field_access.hpp"

namespace shapeflow::coupling {

// How model A's particles feel the gas's pressure gradient.
enum class PressureForce { interpolated, kernel };
PressureForce pressure_force(const std::string& name);  // "interpolated" or "kernel"
std::vector<std::string> pressure_force_names();

class KernelPressureGradient {
 public:
  // `pressure` per unit density (the flow solver's), a global cell vector; `kernel` the void
  // fraction whose weights the particles' forces take. Collective.
  KernelPressureGradient(const flow::StaggeredGrid& grid, Vec pressure, double density,
                         const VoidFraction& kernel);
  // grad p (Pa/m) over the kernel of a particle of `type` at x, orientation q, in this rank's
  // cells.
  Vec3 at(const dem::ParticleType& type, const Vec3& x, const Quat& q) const;

 private:
  const VoidFraction& kernel_;
  std::array<PetscVecHandle, 3> cell_gradient_;  // per axis, cell centred
  std::array<std::unique_ptr<flow::LocalField>, 3> ghosted_;
};

}  // namespace shapeflow::coupling

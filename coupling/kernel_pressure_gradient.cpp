#include "coupling/kernel_pressure_gradient.hpp"

#include "core/error.hpp"
#include "flow/grid_loops.hpp"

namespace shapeflow::coupling {

std::vector<std::string> pressure_force_names() {
  return {"interpolated", "kernel"};
}

PressureForce pressure_force(const std::string& name) {
  if (name == "interpolated") return PressureForce::interpolated;
  if (name == "kernel") return PressureForce::kernel;
  throw InputError("unknown pressure force \"" + name + "\"; the forms are interpolated, kernel");
}

namespace {
// The gradient along d on face n[d] of d (between cells n[d] - 1 and n[d]); none on a
// non-periodic side, where the gas has no momentum unknown.
double face_gradient(const flow::StaggeredGrid& grid, const flow::LocalField& p,
                     const std::array<int, 3>& n, int d) {
  if (grid.boundary_face(d, n[d])) return 0;
  const std::array<int, 3> below = flow::shifted(n, d, -1);
  return (p.at(n) - p.at(below)) /
         (grid.node(flow::pressure, d, n[d]) - grid.node(flow::pressure, d, below[d]));
}
}  // namespace

KernelPressureGradient::KernelPressureGradient(const flow::StaggeredGrid& grid, Vec pressure,
                                               double density, const VoidFraction& kernel)
    : kernel_(kernel) {
  const flow::LocalField p(grid.dm(), pressure);
  for (int d = 0; d < 3; ++d) {
    PETSC_CHECK(DMCreateGlobalVector(grid.dm(), cell_gradient_[std::size_t(d)].out()));
    {
      flow::OwnedField g(grid.dm(), cell_gradient_[std::size_t(d)]);
      flow::for_owned(grid, [&](const std::array<int, 3>& n) {
        g(n[0], n[1], n[2]) =
            0.5 * density *
            (face_gradient(grid, p, n, d) + face_gradient(grid, p, flow::shifted(n, d, 1), d));
      });
    }
    ghosted_[std::size_t(d)] =
        std::make_unique<flow::LocalField>(grid.dm(), cell_gradient_[std::size_t(d)]);
  }
}

Vec3 KernelPressureGradient::at(const dem::ParticleType& type, const Vec3& x, const Quat& q) const {
  return kernel_.kernel_mean(type, x, q, {ghosted_[0].get(), ghosted_[1].get(), ghosted_[2].get()});
}

}  // namespace shapeflow::coupling

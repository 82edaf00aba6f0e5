#include "coupling/grid_fluid.hpp"

#include "coupling/interpolation/trilinear.hpp"

namespace shapeflow::coupling {

GridFluid::GridFluid(const flow::NavierStokes& flow, const Interpolation& scheme, double density,
                     Vec voidage)
    : grid_(flow.grid()), scheme_(scheme), density_(density) {
  if (voidage) {  // beyond a wall, the inside cell's (as the pressure's ghosts)
    voidage_ = std::make_unique<flow::LocalField>(grid_.dm(), voidage);
    flow.fill_boundary_ghosts(flow::pressure, *voidage_);
  }
  for (int c = 0; c < 3; ++c)
    fields_[std::size_t(c)] = std::make_unique<flow::LocalField>(grid_.dm(), flow.velocity(c));
  fields_[3] = std::make_unique<flow::LocalField>(grid_.dm(), flow.pressure_field());
  for (int c = 0; c < 3; ++c) flow.fill_boundary_ghosts(c, *fields_[std::size_t(c)]);
  flow.fill_boundary_ghosts(flow::pressure, *fields_[3]);
}

FluidAtParticle GridFluid::at(const Vec3& x) const {
  FluidAtParticle f;
  // The weights found once for every component's value and derivatives.
  const ComponentWeights w = scheme_.component_weights(grid_, x);
  for (int c = 0; c < 3; ++c) {
    const flow::LocalField& u = *fields_[std::size_t(c)];
    f.velocity(c) = Interpolation::sum(Interpolation::combine(w[std::size_t(c)], -1), u);
    for (int d = 0; d < 3; ++d)
      f.velocity_gradient(c, d) =
          Interpolation::sum(Interpolation::combine(w[std::size_t(c)], d), u);
  }
  const Mat3& g = f.velocity_gradient;
  f.vorticity = Vec3(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
  for (int d = 0; d < 3; ++d)
    f.pressure_gradient(d) =
        density_ * Interpolation::sum(Interpolation::combine(w[flow::pressure], d), *fields_[3]);
  if (voidage_) f.voidage = TrilinearInterpolation().value(grid_, flow::pressure, *voidage_, x);
  return f;
}

}  // namespace shapeflow::coupling

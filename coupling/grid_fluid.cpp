#include "coupling/grid_fluid.hpp"

#include "coupling/interpolation/trilinear.hpp"

namespace shapeflow::coupling {

namespace {
// The pressure's ghosts beyond a wall continued linearly from the first two cells, so that its
// gradient near the wall is the first cells' and not zero, as the flow solver's ghosts (a copy
// of the first cell) would make it. The projection needs no pressure condition at a wall: the
// zero-gradient copy is the solver's convention, not the gas's state. Next to a distributor it
// matters: the gas's pressure falls through the bed's lowest beads, and with the copy the beads
// in the lowest half-cell lost the pressure-gradient force that carries about (1 - eps) of their
// weight (model A). The line overstates it for them, who sit looser than the beads above, and the
// gas's balance, which begins at the lowest centres, does not return it: 4.7% of a fixed bed's
// drop (docs/coupling.md, "Models A and B at the distributor"). The ghosts of a non-periodic side
// lie on the wall itself (flow::StaggeredGrid::node), so the value there is the line's at the wall.
// The sides are filled direction by direction, so an edge's ghost continues its neighbours' ghosts.
void extrapolate_to_walls(const flow::StaggeredGrid& grid, flow::LocalField& field) {
  const flow::IndexRange& o = grid.owned();
  const flow::IndexRange& g = grid.ghosted();
  for (int d = 0; d < 3; ++d) {
    const int n = grid.cells(d);
    if (grid.periodic(d) || n < 2) continue;
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && o.begin[d] != 0) || (side == 1 && o.end[d] != n)) continue;
      const int first = side == 0 ? 0 : n - 1, second = side == 0 ? 1 : n - 2;
      const int ghost_begin = side == 0 ? g.begin[d] : n, ghost_end = side == 0 ? 0 : g.end[d];
      const double x1 = grid.node(flow::pressure, d, first);
      const double x2 = grid.node(flow::pressure, d, second);
      const double wall = grid.node(flow::pressure, d, side == 0 ? -1 : n);
      const double t = (wall - x1) / (x2 - x1);
      for (int a = g.begin[e1]; a < g.end[e1]; ++a)
        for (int b = g.begin[e2]; b < g.end[e2]; ++b) {
          std::array<int, 3> at{};
          at[e1] = a;
          at[e2] = b;
          at[d] = first;
          const double p1 = field.at(at);
          at[d] = second;
          const double p2 = field.at(at);
          for (int ghost = ghost_begin; ghost < ghost_end; ++ghost) {
            at[d] = ghost;
            field(at[0], at[1], at[2]) = p1 + t * (p2 - p1);
          }
        }
    }
  }
}

// In volume-averaged flow the velocity on a side is a flux: the continuity takes eps = 1 there
// (flow/voidage_projection.cpp), so a distributor's face holds the superficial U, where the faces
// inside hold the gas's own, interstitial speed, U / eps in a packed layer. The beads on the
// plate would see the two blended, their drag cut by up to half; the gas entering their cell
// moves at the flux over that cell's voidage.
void interstitial_at_sides(const flow::StaggeredGrid& grid, const flow::LocalField& eps, int d,
                           flow::LocalField& normal_velocity) {
  const flow::IndexRange& o = grid.owned();
  const flow::IndexRange& g = grid.ghosted();
  const int n = grid.cells(d);
  if (grid.periodic(d)) return;
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (int side = 0; side < 2; ++side) {
    if ((side == 0 && o.begin[d] != 0) || (side == 1 && o.end[d] != n)) continue;
    for (int a = g.begin[e1]; a < g.end[e1]; ++a)
      for (int b = g.begin[e2]; b < g.end[e2]; ++b) {
        std::array<int, 3> face{}, cell{};
        face[e1] = cell[e1] = a;
        face[e2] = cell[e2] = b;
        face[d] = side == 0 ? 0 : n;
        cell[d] = side == 0 ? 0 : n - 1;
        normal_velocity(face[0], face[1], face[2]) /= eps.at(cell);
      }
  }
}
}  // namespace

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
  for (int c = 0; c < 3; ++c) {
    flow.fill_boundary_ghosts(c, *fields_[std::size_t(c)]);
    if (voidage_) interstitial_at_sides(grid_, *voidage_, c, *fields_[std::size_t(c)]);
  }
  flow.fill_boundary_ghosts(flow::pressure, *fields_[3]);  // the copy where one cell is all
  extrapolate_to_walls(grid_, *fields_[3]);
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

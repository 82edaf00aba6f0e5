// The convective outflow condition of NavierStokes (docs/flow.md).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/runtime/runtime.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "flow/laplacian.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

// The convective condition d(u)/dt + U_c d(u)/dn = 0 on outflow sides (U_c: their mean outward
// velocity), then one uniform correction of the outflow so that as much leaves as enters (the
// compatibility condition of the pressure equation).
void NavierStokes::advance_outflow() {
  const double dt = settings_.time_step;
  const IndexRange& o = grid_.owned();
  auto outward = [](int side) { return side == 0 ? -1.0 : 1.0; };
  auto kind = [&](int d, int side) { return grid_.boundaries().side[d][side].kind; };
  auto touches = [&](int d, int side) {
    return side == 0 ? o.begin[d] == 0 : o.end[d] == grid_.cells(d);
  };
  auto area = [&](int d, int a, int b) {
    return grid_.axis((d + 1) % 3).width_wrapped(a) * grid_.axis((d + 2) % 3).width_wrapped(b);
  };
  // Net outward flux and outflow area over the owned faces of every side.
  auto fluxes = [&](double& net, double& outflow_area, double& outflow_flux) {
    double local[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      if (grid_.periodic(d)) continue;
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      for (int side = 0; side < 2; ++side) {
        if (!touches(d, side)) continue;
        for (int a = o.begin[e1]; a < o.end[e1]; ++a)
          for (int b = o.begin[e2]; b < o.end[e2]; ++b) {
            const double q = outward(side) * side_normal_[d][side].at(a, b) * area(d, a, b);
            local[0] += q;
            if (kind(d, side) == BoundaryKind::outflow) {
              local[1] += area(d, a, b);
              local[2] += q;
            }
          }
      }
    }
    double all[3];
    MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, grid_.comm());
    net = all[0];
    outflow_area = all[1];
    outflow_flux = all[2];
  };
  double net, outflow_area, outflow_flux;
  fluxes(net, outflow_area, outflow_flux);
  const double convective = std::max(outflow_flux / outflow_area, 0.0);
  const IndexRange& g = grid_.ghosted();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      if (grid_.periodic(d) || kind(d, side) != BoundaryKind::outflow) continue;
      LocalField u(grid_.dm(), velocity_[d]);  // collective: on every rank
      if (!touches(d, side)) continue;
      fill_boundary_ghosts(d, u);
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3, n = grid_.cells(d);
      const int inner = side == 0 ? 1 : n - 1;
      const double spacing = grid_.axis(d).width(side == 0 ? 0 : n - 1);
      for (int a = g.begin[e1]; a < g.end[e1]; ++a)
        for (int b = g.begin[e2]; b < g.end[e2]; ++b) {
          std::array<int, 3> at{};
          at[d] = inner;
          at[e1] = a;
          at[e2] = b;
          double& ub = side_normal_[d][side].at(a, b);
          ub -= dt * convective * (ub - u.at(at)) / spacing;  // upwind along the outward normal
        }
    }
  fluxes(net, outflow_area, outflow_flux);
  const double correction = -net / outflow_area;  // outward velocity added on every outflow face
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      if (grid_.periodic(d) || kind(d, side) != BoundaryKind::outflow) continue;
      for (double& v : side_normal_[d][side].values) v += outward(side) * correction;
      update_known_next_to(d, side);
    }
}

// The known part (nu times the weights of prescribed values) of the rows next to side `side` of
// direction d, after its boundary values changed.
void NavierStokes::update_known_next_to(int d, int side) {
  const IndexRange& o = grid_.owned();
  const int n = grid_.cells(d);
  const int plane = side == 0 ? 1 : n - 1;
  LocalField u(grid_.dm(), velocity_[d]);  // collective: before any rank leaves
  if (plane < o.begin[d] || plane >= o.end[d]) return;
  fill_boundary_ghosts(d, u);
  OwnedField known(grid_.dm(), known_[d]);
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (int a = o.begin[e1]; a < o.end[e1]; ++a)
    for (int b = o.begin[e2]; b < o.end[e2]; ++b) {
      std::array<int, 3> at{};
      at[d] = plane;
      at[e1] = a;
      at[e2] = b;
      const StencilRow r = laplacian_row(grid_, d, at);
      double sum = 0;
      for (int e = 0; e < r.size; ++e)
        if (r.entries[e].known)
          sum += r.entries[e].weight *
                 u.at({at[0] + r.entries[e].offset[0], at[1] + r.entries[e].offset[1],
                       at[2] + r.entries[e].offset[2]});
      known(at[0], at[1], at[2]) = settings_.viscosity * sum;
    }
}

}  // namespace shapeflow::flow

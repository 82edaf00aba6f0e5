#include "flow/les/subgrid_model.hpp"

#include <cmath>

#include "core/error.hpp"
#include "flow/grid_loops.hpp"
#include "flow/les/smagorinsky.hpp"

namespace shapeflow::flow {

std::unique_ptr<SubgridModel> make_subgrid_model(const SubgridSettings& settings) {
  if (settings.model == "none") return nullptr;
  if (settings.model == "smagorinsky") return std::make_unique<Smagorinsky>(settings);
  throw InputError("unknown sub-grid model \"" + settings.model + "\" (known: none, smagorinsky)");
}

std::vector<std::string> subgrid_model_names() {
  return {"none", "smagorinsky"};
}

double strain_rate_magnitude(const StaggeredGrid& grid, const VelocityView& u,
                             const std::array<int, 3>& n) {
  double g[3][3];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) {
      if (d == c) {  // between the cell's two faces
        g[c][c] =
            (u[c]->at(shifted(n, c, 1)) - u[c]->at(n)) / grid.control_width(pressure, c, n[c]);
        continue;
      }
      // Centred along d on each of the cell's two c-faces, then their mean.
      auto across = [&](const std::array<int, 3>& f) {
        return (u[c]->at(shifted(f, d, 1)) - u[c]->at(shifted(f, d, -1))) /
               (grid.node(c, d, f[d] + 1) - grid.node(c, d, f[d] - 1));
      };
      g[c][d] = 0.5 * (across(n) + across(shifted(n, c, 1)));
    }
  double sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double s = 0.5 * (g[i][j] + g[j][i]);
      sum += s * s;
    }
  return std::sqrt(2 * sum);
}

FrictionVelocities friction_velocities(const StaggeredGrid& grid, const VelocityView& u,
                                       double viscosity) {
  // Per side: the area-weighted sums of du_t/dn for the two tangential components, and the area.
  double sums[3][2][4] = {};
  const IndexRange& o = grid.owned();
  for (int d = 0; d < 3; ++d) {
    if (grid.periodic(d)) continue;
    const int n = grid.cells(d);
    for (int s = 0; s < 2; ++s) {
      if (grid.boundaries().side[d][s].kind != BoundaryKind::wall) continue;
      if ((s == 0 && o.begin[d] != 0) || (s == 1 && o.end[d] != n)) continue;
      const int first = s == 0 ? 0 : n - 1, ghost = s == 0 ? -1 : n;
      for (int t = 0; t < 3; ++t) {
        if (t == d) continue;
        const int slot = t < d ? t : t - 1;  // which of the two tangential components
        const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
        for (int a = o.begin[e1]; a < o.end[e1]; ++a)
          for (int b = o.begin[e2]; b < o.end[e2]; ++b) {
            std::array<int, 3> inside{}, wall{};
            inside[e1] = wall[e1] = a;
            inside[e2] = wall[e2] = b;
            inside[d] = first;
            wall[d] = ghost;
            if (grid.boundary_face(t, inside[t])) continue;  // a side's own face
            const double area =
                grid.control_width(t, e1, inside[e1]) * grid.control_width(t, e2, inside[e2]);
            // Outward from the wall: the gradient along the inward normal.
            const double gradient = (u[t]->at(inside) - u[t]->at(wall)) /
                                    std::abs(grid.node(t, d, first) - grid.node(t, d, ghost));
            sums[d][s][slot] += area * gradient;
            if (slot == 0) sums[d][s][2] += area;
          }
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &sums[0][0][0], 3 * 2 * 4, MPI_DOUBLE, MPI_SUM, grid.comm());
  FrictionVelocities out{};
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s)
      if (sums[d][s][2] > 0) {
        const double g0 = sums[d][s][0] / sums[d][s][2], g1 = sums[d][s][1] / sums[d][s][2];
        out[d][s] = std::sqrt(viscosity * std::sqrt(g0 * g0 + g1 * g1));
      }
  return out;
}

}  // namespace shapeflow::flow

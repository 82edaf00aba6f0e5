#include "flow/les/subgrid_stress.hpp"

#include <algorithm>

#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

double subgrid_stress_divergence_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& n,
                                    const VelocityView& u, const LocalField& nu_t) {
  const std::array<double, 3> width{grid.control_width(c, 0, n[0]), grid.control_width(c, 1, n[1]),
                                    grid.control_width(c, 2, n[2])};
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    const double area = width[(d + 1) % 3] * width[(d + 2) % 3];
    if (d == c) {  // the faces along c are the centres of cells n - e_c and n
      auto stress = [&](const std::array<int, 3>& m) {
        const double s =
            (u[c]->at(shifted(m, c, 1)) - u[c]->at(m)) / grid.control_width(pressure, c, m[c]);
        return 2 * nu_t.at(m) * s;
      };
      total += area * (stress(n) - stress(shifted(n, c, -1)));
      continue;
    }
    // The faces across d are the edges at d-faces n_d and n_d + 1 of this c-face.
    auto stress = [&](int face) {
      std::array<int, 3> a = n;
      a[d] = face;
      const double du_c = (u[c]->at(a) - u[c]->at(shifted(a, d, -1))) /
                          (grid.node(c, d, face) - grid.node(c, d, face - 1));
      const double du_d = (u[d]->at(a) - u[d]->at(shifted(a, c, -1))) /
                          (grid.node(d, c, n[c]) - grid.node(d, c, n[c] - 1));
      const auto b = shifted(a, c, -1);
      const double nu = 0.25 * (nu_t.at(a) + nu_t.at(b) + nu_t.at(shifted(a, d, -1)) +
                                nu_t.at(shifted(b, d, -1)));
      return nu * (du_c + du_d);  // 2 nu S_cd
    };
    total += area * (stress(n[d] + 1) - stress(n[d]));
  }
  return total;
}

namespace {
int pair_of(int c, int d) {
  return c + d - 1;
}  // (0,1) -> 0, (0,2) -> 1, (1,2) -> 2
}  // namespace

void SubgridStress::tabulate(const StaggeredGrid& grid, const VelocityView& u,
                             const LocalField& nu_t) {
  const IndexRange& o = grid.owned();
  std::size_t total = 1;
  for (int d = 0; d < 3; ++d) {
    begin_[d] = o.begin[d] - 1;
    size_[d] = o.size(d) + 2;
    total *= std::size_t(size_[d]);
  }
  for (int k = 0; k < 3; ++k) {
    normal_[std::size_t(k)].resize(total);
    shear_[std::size_t(k)].resize(total);
  }
  std::array<int, 3> m;
  for (m[2] = begin_[2]; m[2] < begin_[2] + size_[2]; ++m[2])
    for (m[1] = begin_[1]; m[1] < begin_[1] + size_[1]; ++m[1])
      for (m[0] = begin_[0]; m[0] < begin_[0] + size_[0]; ++m[0]) {
        const std::size_t at = index(m);
        for (int c = 0; c < 3; ++c) {
          const double s =
              (u[c]->at(shifted(m, c, 1)) - u[c]->at(m)) / grid.control_width(pressure, c, m[c]);
          normal_[std::size_t(c)][at] = 2 * nu_t.at(m) * s;
        }
        // The edge at the lower c- and d-faces of cell m, as the per-point form evaluates it for
        // component c (c < d).
        for (int c = 0; c < 3; ++c)
          for (int d = c + 1; d < 3; ++d) {
            // Beyond a wall two ghost nodes coincide; such an edge is never differenced.
            const double along_d = grid.node(c, d, m[d]) - grid.node(c, d, m[d] - 1);
            const double along_c = grid.node(d, c, m[c]) - grid.node(d, c, m[c] - 1);
            if (along_d == 0 || along_c == 0) {
              shear_[std::size_t(pair_of(c, d))][at] = 0;
              continue;
            }
            const double du_c = (u[c]->at(m) - u[c]->at(shifted(m, d, -1))) / along_d;
            const double du_d = (u[d]->at(m) - u[d]->at(shifted(m, c, -1))) / along_c;
            const auto b = shifted(m, c, -1);
            const double nu = 0.25 * (nu_t.at(m) + nu_t.at(b) + nu_t.at(shifted(m, d, -1)) +
                                      nu_t.at(shifted(b, d, -1)));
            shear_[std::size_t(pair_of(c, d))][at] = nu * (du_c + du_d);
          }
      }
}

double SubgridStress::divergence_at(const StaggeredGrid& grid, int c,
                                    const std::array<int, 3>& n) const {
  const std::array<double, 3> width{grid.control_width(c, 0, n[0]), grid.control_width(c, 1, n[1]),
                                    grid.control_width(c, 2, n[2])};
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    const double area = width[(d + 1) % 3] * width[(d + 2) % 3];
    if (d == c) {
      const std::vector<double>& t = normal_[std::size_t(c)];
      total += area * (t[index(n)] - t[index(shifted(n, c, -1))]);
      continue;
    }
    const std::vector<double>& t = shear_[std::size_t(pair_of(std::min(c, d), std::max(c, d)))];
    total += area * (t[index(shifted(n, d, 1))] - t[index(n)]);
  }
  return total;
}

}  // namespace shapeflow::flow

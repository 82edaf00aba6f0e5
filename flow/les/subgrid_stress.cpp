#include "flow/les/subgrid_stress.hpp"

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

}  // namespace shapeflow::flow

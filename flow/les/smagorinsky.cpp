#include "flow/les/smagorinsky.hpp"

#include <cmath>
#include <limits>

#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

void Smagorinsky::eddy_viscosity(const StaggeredGrid& grid, const VelocityView& u, double viscosity,
                                 Vec eddy) {
  friction_ = flow::friction_velocities(grid, u, viscosity);
  OwnedField nu_t(grid.dm(), eddy);
  for_owned(grid, [&](const std::array<int, 3>& n) {
    double volume = 1;
    for (int d = 0; d < 3; ++d) volume *= grid.control_width(pressure, d, n[d]);
    // Van Driest (eq 18) with the nearest wall's y+.
    double nearest = std::numeric_limits<double>::infinity(), u_tau = 0;
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) {
        if (friction_[d][s] <= 0) continue;
        const double wall = s == 0 ? grid.axis(d).lower() : grid.axis(d).upper();
        const double y = std::abs(grid.node(pressure, d, n[d]) - wall);
        if (y < nearest) {
          nearest = y;
          u_tau = friction_[d][s];
        }
      }
    const double damping =
        u_tau > 0 ? 1 - std::exp(-nearest * u_tau / viscosity / settings_.van_driest_constant) : 1;
    const double length = settings_.smagorinsky_constant * std::cbrt(volume) * damping;
    nu_t(n[0], n[1], n[2]) = length * length * strain_rate_magnitude(grid, u, n);  // eqs 17, 19
  });
}

}  // namespace shapeflow::flow

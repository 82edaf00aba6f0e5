// flow/convection: the upwind blend of the convection's face values. A shear wave
// v = A sin(k x) carried by a uniform stream U (an exact solution of the Euler equations: it
// travels unchanged) keeps its amplitude with the central scheme, and with the blend gamma decays
// at the rate of the numerical viscosity the blend adds, from its modified equation on the grid:
//   sigma = gamma U (1 - cos kh) / h   (-> gamma U h k^2 / 2 as kh -> 0),
// and so along each direction the wave can travel.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/field_access.hpp"
#include "tests/flow/flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

// The wave's amplitude from the mean square of component c, sqrt(2 <v^2>).
double amplitude(const NavierStokes& flow, int c) {
  const StaggeredGrid& g = flow.grid();
  const OwnedField v(g.dm(), flow.velocity(c));
  const IndexRange& o = g.owned();
  double sums[2] = {0, 0};
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i) sums[0] += v(i, j, k) * v(i, j, k), sums[1] += 1;
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, g.comm());
  return std::sqrt(2 * sums[0] / sums[1]);
}

struct Decay {
  double measured, expected;
};

// The wave in component `wave` along direction `along`, carried by U along `along`.
Decay shear_wave(double upwinding, int along, int wave) {
  const int n = 32;
  std::array<Axis, 3> axes{Axis::uniform(0, 2 * pi, 4, true), Axis::uniform(0, 2 * pi, 4, true),
                           Axis::uniform(0, 2 * pi, 4, true)};
  axes[std::size_t(along)] = Axis::uniform(0, 2 * pi, n, true);
  const StaggeredGrid grid(MPI_COMM_WORLD, axes, Boundaries::all_periodic());
  const double U = 1, A = 0.01, h = 2 * pi / n;
  FlowSettings settings;
  settings.viscosity = 1e-9;         // inviscid, in effect
  settings.time_step = 0.2 * h / U;  // Courant 0.2
  settings.upwinding = upwinding;
  settings.viscous = FlowSettings::Viscous::explicit_ab2;
  NavierStokes flow(grid, settings);
  flow.set_velocity([&](const Vec3& x) {
    Vec3 u = Vec3::Zero();
    u(along) = U;
    u(wave) = A * std::sin(x(along));
    return u;
  });
  const double start = amplitude(flow, wave);
  const int steps = 5 * n;  // one passage through the box
  for (int s = 0; s < steps; ++s) flow.step();
  const double t = steps * settings.time_step;
  const double sigma = upwinding * U * (1 - std::cos(h)) / h;
  return {-std::log(amplitude(flow, wave) / start) / t, sigma};
}

TEST(Convection, CentralSchemeCarriesAShearWaveUndamped) {
  const Decay d = shear_wave(0.0, 0, 1);
  // All the time scheme's: the first step (explicit Euler) grows the wave by (Co sin kh)^2 / 2,
  // 7.6e-4, AB2's steps after it by (Co sin kh)^4 / 4 each, 6e-7.
  const double h = 2 * pi / 32, co = 0.2, t = 5 * 32 * co * h;
  const double euler = std::pow(co * std::sin(h), 2) / 2, ab2 = std::pow(co * std::sin(h), 4) / 4;
  const double expected = -(euler + 159 * ab2) / t;
  std::printf("central: decay rate %.3e (the time scheme's %.3e)\n", d.measured, expected);
  EXPECT_NEAR(d.measured, expected, 0.1 * std::abs(expected));
}

TEST(Convection, UpwindBlendDampsAShearWaveAtItsNumericalViscosity) {
  for (const double gamma : {0.25, 1.0})
    for (const auto& [along, wave] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{2, 0}}) {
      const Decay d = shear_wave(gamma, along, wave);
      std::printf("gamma %.2f, wave %d along %d: decay rate %.5f, modified equation %.5f\n", gamma,
                  wave, along, d.measured, d.expected);
      EXPECT_NEAR(d.measured / d.expected, 1.0, 0.02);  // AB2's time error: O(Co sigma dt)
    }
}

TEST(Convection, RefusesAnUpwindingOutsideZeroToOne) {
  const auto grid = test::periodic_box(MPI_COMM_WORLD, 8);
  FlowSettings settings;
  settings.upwinding = 1.5;
  EXPECT_THROW(NavierStokes(grid, settings), Error);
}

}  // namespace
}  // namespace shapeflow::flow

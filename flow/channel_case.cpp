#include "flow/channel_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "flow/les/subgrid_model.hpp"

namespace shapeflow::flow {

void declare_channel_keys(Schema& s) {
  s.real("channel.half_height").with_unit("m").positive().describe("h: the walls are 2 h apart");
  s.real_list("channel.size")
      .with_unit("h")
      .by_default(std::vector<double>{4 * M_PI, 4 * M_PI / 3})
      .describe(
          "periodic lengths along x (the stream) and z (Moser, Kim & Mansour 1999: 4 pi, "
          "4 pi / 3)");
  s.real_list("channel.cells").describe("cells along x, y (wall to wall) and z");
  s.real("channel.wall_refinement")
      .at_least(0)
      .by_default(2.0)
      .describe("beta of the tanh clustering of y towards the walls (0: uniform)");
  s.real("flow.viscosity").with_unit("m^2/s").positive().describe("kinematic viscosity");
  s.real("flow.density")
      .with_unit("kg/m^3")
      .positive()
      .by_default(1.0)
      .describe("fluid density (for the particles' loads)");
  s.real("flow.bulk_velocity")
      .with_unit("m/s")
      .at_least(0)
      .by_default(0.0)
      .describe("hold the mean stream-wise velocity at this value (constant mass flux)");
  s.real("flow.friction_velocity")
      .with_unit("m/s")
      .at_least(0)
      .by_default(0.0)
      .describe("drive by the constant pressure gradient u_tau^2 / h of this friction velocity");
  s.string("flow.subgrid")
      .one_of(subgrid_model_names())
      .by_default(std::string("smagorinsky"))
      .describe("sub-grid model of the LES (none: DNS)");
  s.real("flow.smagorinsky_constant")
      .positive()
      .by_default(0.1)
      .describe("C_SGS of the paper's eq 17 (0.1 for channels, Moin & Kim 1982)");
  s.real("flow.van_driest_constant")
      .positive()
      .by_default(25.0)
      .describe("A+ of the Van Driest damping, eq 18");
  s.string("flow.viscous_term")
      .one_of({"auto", "implicit", "explicit"})
      .by_default(std::string("auto"))
      .describe(
          "the viscous term by Crank-Nicolson (three Krylov solves a step) or explicitly "
          "with convection (AB2: none, stable to a viscous number of 1/4); auto: explicit "
          "when the time step's viscous number is at most 0.2");
  s.real("flow.initial_perturbation")
      .at_least(0)
      .at_most(1)
      .by_default(0.2)
      .describe("amplitude of the initial vortices and streaks, in units of the bulk velocity");
  s.integer("flow.seed").at_least(0).by_default(std::int64_t{1}).describe("phases of the start");
  s.real("run.end_time").with_unit("s").positive().describe("simulated time");
  s.real("run.time_step")
      .with_unit("s")
      .at_least(0)
      .by_default(0.0)
      .describe("time step (0: from run.courant)");
  s.real("run.courant")
      .positive()
      .at_most(0.9)
      .by_default(0.4)
      .describe(
          "Courant sum dt (|u|/dx + |v|/dy + |w|/dz) of the time step, at the centre-line "
          "velocity 1.2 U_b and fluctuations 0.15 U_b across the stream");
  s.real("run.statistics_start")
      .with_unit("s")
      .at_least(0)
      .by_default(0.0)
      .describe("statistics are accumulated from this time on (after the transient)");
  s.integer("run.statistics_every")
      .at_least(1)
      .by_default(std::int64_t{5})
      .describe("steps between samples of the statistics");
}

double dean_bulk_velocity(double u_tau, double h, double nu) {
  const double re_tau = u_tau * h / nu;
  const double re_bulk = std::pow(2 * re_tau / std::sqrt(0.073 / 2), 8.0 / 7.0);
  return re_bulk * nu / (2 * h);
}

double dean_friction_velocity(double u_b, double h, double nu) {
  return std::sqrt(0.073 / 2 * std::pow(2 * h * u_b / nu, -0.25)) * u_b;
}

ChannelSetup build_channel(const Case& c, MPI_Comm comm) {
  ChannelSetup ch;
  ch.half_height = c.real("channel.half_height");
  const double h = ch.half_height;
  const auto& size = c.real_list("channel.size");
  if (size.size() != 2 || !(size[0] > 0) || !(size[1] > 0))
    c.fail("channel.size", "expected two positive lengths [x, z] in units of h");
  const auto& cells = c.real_list("channel.cells");
  if (cells.size() != 3) c.fail("channel.cells", "expected three numbers of cells [x, y, z]");
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) {
    if (!(cells[d] >= 2) || cells[d] != std::floor(cells[d]) || cells[d] > 4096)
      c.fail("channel.cells", "expected whole numbers of cells from 2 to 4096");
    n[d] = int(cells[d]);
  }
  const double beta = c.real("channel.wall_refinement");
  std::array<Axis, 3> axes{
      Axis::uniform(0, size[0] * h, n[0], true),
      beta > 0 ? Axis::wall_refined(0, 2 * h, n[1], beta) : Axis::uniform(0, 2 * h, n[1]),
      Axis::uniform(0, size[1] * h, n[2], true)};
  Boundaries b;
  b.side[0] = {BoundaryCondition{BoundaryKind::periodic, Vec3::Zero(), {}},
               BoundaryCondition{BoundaryKind::periodic, Vec3::Zero(), {}}};
  b.side[2] = b.side[0];
  b.side[1] = {BoundaryCondition::wall(), BoundaryCondition::wall()};
  ch.grid = std::make_unique<StaggeredGrid>(comm, std::move(axes), b);

  FlowSettings& s = ch.settings;
  s.viscosity = c.real("flow.viscosity");
  ch.density = c.real("flow.density");
  ch.bulk_velocity = c.real("flow.bulk_velocity");
  ch.friction_velocity = c.real("flow.friction_velocity");
  if ((ch.bulk_velocity > 0) == (ch.friction_velocity > 0))
    c.fail("flow.bulk_velocity",
           "give exactly one of flow.bulk_velocity (constant mass flux) and "
           "flow.friction_velocity (constant pressure gradient)");
  s.bulk_velocity = ch.bulk_velocity;
  if (ch.friction_velocity > 0)
    s.body_force = Vec3(ch.friction_velocity * ch.friction_velocity / h, 0, 0);
  ch.expected_bulk_velocity = ch.bulk_velocity > 0
                                  ? ch.bulk_velocity
                                  : dean_bulk_velocity(ch.friction_velocity, h, s.viscosity);
  s.subgrid.model = c.string("flow.subgrid");
  s.subgrid.smagorinsky_constant = c.real("flow.smagorinsky_constant");
  s.subgrid.van_driest_constant = c.real("flow.van_driest_constant");
  // Convection by AB2 is stable to a Courant number of about 0.5 with central differences; the
  // viscous term is implicit (Crank-Nicolson), so only convection limits the step: the Courant
  // sum dt (|u|/dx + |v|/dy + |w|/dz) at the centre-line velocity 1.2 U_b and cross-stream
  // fluctuations of 0.15 U_b (about 2 u_tau), with the centre's dy.
  const double ub = ch.expected_bulk_velocity;
  const Axis& y = ch.grid->axis(1);
  const double rate = 1.2 * ub / ch.grid->axis(0).smallest_width() +
                      0.15 * ub / y.width(y.cells() / 2) +
                      0.15 * ub / ch.grid->axis(2).smallest_width();
  s.time_step =
      c.real("run.time_step") > 0 ? c.real("run.time_step") : c.real("run.courant") / rate;
  const double viscous_number = flow::viscous_number(*ch.grid, s.viscosity, s.time_step);
  const std::string& viscous = c.string("flow.viscous_term");
  const bool explicit_viscous =
      viscous == "explicit" || (viscous == "auto" && viscous_number <= 0.2);
  if (explicit_viscous && viscous_number > 0.25)
    c.fail("flow.viscous_term",
           fmt::format("the explicit viscous term needs a viscous number of at most 1/4; the "
                       "time step {:.3g} s gives {:.3g}",
                       s.time_step, viscous_number));
  s.viscous = explicit_viscous ? FlowSettings::Viscous::explicit_ab2
                               : FlowSettings::Viscous::crank_nicolson;
  ch.end_time = c.real("run.end_time");
  ch.statistics_start = c.real("run.statistics_start");
  if (ch.statistics_start >= ch.end_time)
    c.fail("run.statistics_start",
           fmt::format("must come before run.end_time ({:g} s)", ch.end_time));
  ch.statistics_every = int(c.integer("run.statistics_every"));
  ch.perturbation = c.real("flow.initial_perturbation");
  ch.seed = long(c.integer("flow.seed"));
  return ch;
}

void set_turbulent_start(NavierStokes& flow, double h, double bulk, double amplitude, long seed) {
  const StaggeredGrid& grid = flow.grid();
  const double lx = grid.axis(0).length(), lz = grid.axis(2).length();
  // Three vortex modes and their streaks, wavelengths of the order of the near-wall streak
  // spacing to the channel's width, phases drawn once (the same on every rank).
  struct Mode {
    int kx, kz;
    double phase_x, phase_z;
  };
  std::mt19937_64 random{std::uint64_t(seed)};
  std::uniform_real_distribution<double> phase(0, 2 * M_PI);
  std::vector<Mode> modes;
  for (const auto& [kx, kz] : {std::pair{1, 2}, std::pair{2, 3}, std::pair{3, 5}})
    modes.push_back({kx, kz, phase(random), phase(random)});
  const double a = amplitude * bulk / double(modes.size());
  flow.set_velocity([&](const Vec3& x) {
    const double eta = x.y() / h - 1;  // -1 at the lower wall, 1 at the upper
    const double wall = std::max(0.0, 1 - std::abs(eta));
    Vec3 u(8.0 / 7.0 * bulk * std::pow(wall, 1.0 / 7.0), 0, 0);
    for (const Mode& m : modes) {
      const double ax = 2 * M_PI * m.kx / lx, bz = 2 * M_PI * m.kz / lz;
      const double sx = std::sin(ax * x.x() + m.phase_x);
      // psi = (A / bz) (1 - eta^2)^2 sin(bz z) sin(ax x): v = dpsi/dz, w = -dpsi/dy, no slip
      // at the walls, |v| up to A.
      const double f = std::pow(1 - eta * eta, 2), df = -4 * eta * (1 - eta * eta) / h;
      const double cz = std::cos(bz * x.z() + m.phase_z), sz = std::sin(bz * x.z() + m.phase_z);
      u.y() += a * f * cz * sx;
      u.z() -= a * df / bz * sz * sx;
      // Streaks: u' = A (1 - eta^2) cos(bz z), independent of x (divergence free).
      u.x() += a * (1 - eta * eta) * cz;
    }
    return u;
  });
}

}  // namespace shapeflow::flow

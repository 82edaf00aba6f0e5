#include "coupling/bed_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <mpi.h>

#include "core/error.hpp"
#include "coupling/distributor.hpp"
#include "coupling/point_particle_coupling.hpp"

namespace shapeflow::coupling {

void declare_bed_keys(Schema& s) {
  s.real_list("bed.size")
      .with_unit("m")
      .describe("width (x), depth (y) and height (z) of the column; the distributor at z = 0");
  s.real_list("bed.cells").describe("cells along x, y and z (a cell of about 2 to 3 diameters)");
  s.real("bed.inflow_velocity")
      .with_unit("m/s")
      .positive()
      .describe("superficial gas velocity through the distributor");
  s.real("bed.distributor_nonuniformity")
      .at_least(0)
      .at_most(0.5)
      .by_default(0.0)
      .describe(
          "root-mean-square deviation of the distributor's inflow from uniform, relative, one "
          "random value per gas cell of the plate, the flux unchanged (0: exactly uniform, as "
          "no real plate is; coupling/distributor.hpp)");
  s.integer("bed.distributor_seed")
      .at_least(0)
      .by_default(std::int64_t{1})
      .describe("seed of the distributor's pattern (another seed, another plate)");
  s.real_list("bed.processors")
      .by_default(std::vector<double>{0, 0, 0})
      .describe(
          "MPI ranks along x, y and z (0: PETSc decides); a tall bed balances its particles "
          "over ranks side by side, [N, 1, 1], not one above the other");
  s.string("bed.gas_walls")
      .one_of({"no-slip", "free-slip"})
      .by_default(std::string("no-slip"))
      .describe(
          "the gas at the four side walls (free-slip where the cells are too coarse for the "
          "walls' boundary layer to matter); the particles collide with them in either case");
  s.real("flow.viscosity").with_unit("m^2/s").positive().describe("kinematic viscosity of the gas");
  s.real("flow.density").with_unit("kg/m^3").positive().describe("gas density");
  s.real("flow.upwinding")
      .at_least(0)
      .at_most(1)
      .by_default(0.5)
      .describe(
          "blend of the convection's face values towards upwind (0: central; the bed's cell "
          "Reynolds numbers of hundreds need some, flow/convection.hpp)");
  s.real("coupling.kernel_half_width")
      .with_unit("m")
      .at_least(0)
      .by_default(0.0)
      .describe(
          "b of the void fraction's smoothing kernel, from the widest cell to two of the "
          "narrowest (0: two of the narrowest, the smoothest the ghost layers allow)");
  s.real("coupling.minimum_voidage")
      .positive()
      .at_most(0.9)
      .by_default(0.2)
      .describe(
          "the void fraction is held above this (cells where particles overlap in the kernel)");
  s.string("coupling.volume_averaged_model")
      .one_of({"A", "B"})
      .by_default(std::string("A"))
      .describe(
          "Zhou et al. 2010's momentum form: A, the gas keeps -eps grad p and the particles feel "
          "-V_p grad p; B, the gas -grad p and the particles their drag over eps and Archimedes' "
          "upthrust");
  s.string("coupling.pressure_force")
      .one_of(pressure_force_names())
      .by_default(std::string("interpolated"))
      .describe(
          "model A's pressure-gradient force: interpolated at the particles' centres, or "
          "\"kernel\", the cells' gradients over the void fraction's kernel, which conserves the "
          "momentum between the phases exactly (docs/coupling.md, \"A conservative model A\")");
  s.real("run.end_time").with_unit("s").positive().describe("simulated time");
  s.real("run.time_step")
      .with_unit("s")
      .at_least(0)
      .by_default(0.0)
      .describe("the gas's time step (0: from run.courant)");
  s.real("run.courant")
      .positive()
      .at_most(0.9)
      .by_default(0.3)
      .describe(
          "Courant number dt U / h_min of the time step at U = 4 times the inflow velocity "
          "(the gas between particles and around bubbles runs several times faster)");
  s.real("run.statistics_start")
      .with_unit("s")
      .at_least(0)
      .by_default(0.0)
      .describe("time-averaged voidage and orientations from this time on (after the start-up)");
  s.integer("run.statistics_every")
      .at_least(1)
      .by_default(std::int64_t{10})
      .describe("gas steps between samples of the time averages");
}

BedSetup build_bed(const Case& c, MPI_Comm comm) {
  BedSetup bed;
  const auto& size = c.real_list("bed.size");
  if (size.size() != 3 || !(size[0] > 0 && size[1] > 0 && size[2] > 0))
    c.fail("bed.size", "expected three positive lengths [width, depth, height]");
  const auto& cells = c.real_list("bed.cells");
  if (cells.size() != 3) c.fail("bed.cells", "expected three numbers of cells [x, y, z]");
  std::array<flow::Axis, 3> axes{flow::Axis::uniform(0, 1, 2), flow::Axis::uniform(0, 1, 2),
                                 flow::Axis::uniform(0, 1, 2)};
  for (int d = 0; d < 3; ++d) {
    if (!(cells[d] >= 1) || cells[d] != std::floor(cells[d]) || cells[d] > 4096)
      c.fail("bed.cells", "expected whole numbers of cells from 1 to 4096");
    axes[std::size_t(d)] = flow::Axis::uniform(0, size[d], int(cells[d]));
  }
  bed.inflow_velocity = c.real("bed.inflow_velocity");
  const DistributorPattern distributor = [&] {
    try {
      return DistributorPattern(axes[0], axes[1], bed.inflow_velocity,
                                c.real("bed.distributor_nonuniformity"),
                                std::uint64_t(c.integer("bed.distributor_seed")));
    } catch (const Error& e) {
      c.fail("bed.distributor_nonuniformity", e.what());
    }
  }();
  const Vec3 inflow(0, 0, bed.inflow_velocity);
  const auto side = c.string("bed.gas_walls") == "no-slip" ? flow::BoundaryCondition::wall()
                                                           : flow::BoundaryCondition::slip();
  flow::Boundaries b;
  b.side[0] = {side, side};
  b.side[1] = {side, side};
  b.side[2] = {distributor.inflow(), flow::BoundaryCondition::outflow(inflow)};
  // Three ghost layers, one more than the flow's stencils need: the void fraction's kernel
  // (up to two cells) spreads from a clump's spheres, which stand out of a rank's cells by up to
  // their offset from the particle's centre and by the distance a particle travels before the
  // DEM migrates it.
  const auto& processors = c.real_list("bed.processors");
  if (processors.size() != 3) c.fail("bed.processors", "expected three numbers of ranks [x, y, z]");
  std::array<int, 3> layout{};
  int ranks = 1, product = 1;
  MPI_Comm_size(comm, &ranks);
  for (int d = 0; d < 3; ++d) {
    if (!(processors[d] >= 0) || processors[d] != std::floor(processors[d]))
      c.fail("bed.processors", "expected whole numbers of ranks (0: PETSc decides)");
    layout[std::size_t(d)] = int(processors[d]);
    product *= std::max(1, layout[std::size_t(d)]);
  }
  if (layout[0] > 0 && layout[1] > 0 && layout[2] > 0 && product != ranks)
    c.fail("bed.processors", fmt::format("{} x {} x {} ranks for a run on {}", layout[0], layout[1],
                                         layout[2], ranks));
  if (ranks % product != 0)
    c.fail("bed.processors", fmt::format("{} ranks do not divide into {}", ranks, product));
  bed.grid = std::make_unique<flow::StaggeredGrid>(comm, std::move(axes), b, 3, layout);
  const flow::StaggeredGrid& grid = *bed.grid;

  double narrowest = 1e300, widest = 0;
  for (int d = 0; d < 3; ++d) {
    narrowest = std::min(narrowest, grid.axis(d).smallest_width());
    widest = std::max(widest, grid.axis(d).width(0));
  }
  bed.kernel_half_width = c.real("coupling.kernel_half_width") > 0
                              ? c.real("coupling.kernel_half_width")
                              : 2 * narrowest;
  if (bed.kernel_half_width < widest * (1 - 1e-9) ||
      bed.kernel_half_width > 2 * narrowest * (1 + 1e-9))
    c.fail(c.real("coupling.kernel_half_width") > 0 ? "coupling.kernel_half_width" : "bed.cells",
           fmt::format("the void fraction's kernel half-width {:.4g} m must lie between the widest "
                       "cell ({:.4g} m) and two of the narrowest ({:.4g} m): make the cells more "
                       "nearly cubic",
                       bed.kernel_half_width, widest, 2 * narrowest));
  bed.minimum_voidage = c.real("coupling.minimum_voidage");
  bed.model = volume_averaged_model(c.string("coupling.volume_averaged_model"));
  bed.pressure_force = pressure_force(c.string("coupling.pressure_force"));
  if (bed.pressure_force == PressureForce::kernel &&
      bed.model != flow::NavierStokes::VolumeAveragedModel::a)
    c.fail("coupling.pressure_force",
           "\"kernel\" is model A's pressure-gradient force; model B's particles feel "
           "Archimedes' upthrust instead");

  flow::FlowSettings& s = bed.settings;
  s.viscosity = c.real("flow.viscosity");
  bed.density = c.real("flow.density");
  s.upwinding = c.real("flow.upwinding");
  s.body_force = c.vec3("dem.gravity");  // the gas's own weight: its hydrostatic pressure
  s.time_step = c.real("run.time_step") > 0
                    ? c.real("run.time_step")
                    : c.real("run.courant") * narrowest / (4 * bed.inflow_velocity);
  // Explicit (no solves) where AB2 allows it with a margin.
  s.viscous = flow::viscous_number(grid, s.viscosity, s.time_step) <= 0.2
                  ? flow::FlowSettings::Viscous::explicit_ab2
                  : flow::FlowSettings::Viscous::crank_nicolson;
  bed.end_time = c.real("run.end_time");
  bed.statistics_start = c.real("run.statistics_start");
  if (bed.statistics_start >= bed.end_time)
    c.fail("run.statistics_start",
           fmt::format("must come before run.end_time ({:g} s)", bed.end_time));
  bed.statistics_every = int(c.integer("run.statistics_every"));
  return bed;
}

}  // namespace shapeflow::coupling

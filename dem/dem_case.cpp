#include "dem/dem_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <mpi.h>

#include "core/error.hpp"
#include "core/runtime/wall_clock_trigger.hpp"
#include "core/shapes/shape_factory.hpp"
#include "dem/placement.hpp"

namespace shapeflow::dem {

namespace {
std::vector<double> zero3() {
  return {0.0, 0.0, 0.0};
}
}  // namespace

void declare_dem_keys(Schema& s, const CaseFile& file, bool embedded) {
  if (embedded)
    s.real("dem.time_step")
        .with_unit("s")
        .at_least(0)
        .by_default(0.0)
        .describe("largest particle time step (0: the fluid's; sub-steps divide the fluid's)");
  else
    s.real("dem.time_step").with_unit("s").positive().describe("time step");
  if (!embedded) s.real("dem.end_time").with_unit("s").positive().describe("simulated time");
  s.string("dem.integrator")
      .one_of(rotation_integrator_names())
      .by_default(std::string("seelen_2016"))
      .describe("quaternion rotation scheme");
  s.string("dem.normal_model")
      .one_of(normal_model_names())
      .by_default(std::string("walton_braun"))
      .describe("normal contact law");
  s.real_list("dem.gravity")
      .with_unit("m/s^2")
      .by_default(std::vector<double>{0, 0, -9.81})
      .describe("gravitational acceleration");
  s.real("dem.skin")
      .with_unit("m")
      .at_least(0)
      .by_default(0.0)
      .describe(
          "neighbour-list skin (0: a quarter of the smallest particle's volume-equivalent radius)");
  s.real("dem.impact_speed")
      .with_unit("m/s")
      .at_least(0)
      .by_default(0.0)
      .describe("largest expected impact speed for the time-step check (0: estimated)");
  s.string("dem.wall_contacts")
      .one_of({"soft", "hard"})
      .by_default(std::string("soft"))
      .describe(
          "walls as soft contacts (the normal law and Mindlin's tangential spring), or as "
          "instantaneous frictionless rebounds with the restitution (point particles: no "
          "time step resolves them)");
  s.string("dem.particle_contacts")
      .one_of({"soft", "hard"})
      .by_default(std::string("soft"))
      .describe(
          "collisions between particles as soft contacts (the normal law and Mindlin's "
          "tangential spring), or as instantaneous frictionless impulses detected a step ahead "
          "(dilute point particles: no time step resolves them)");
  s.boolean("dem.force_time_step")
      .by_default(false)
      .describe("run even if a contact is resolved by fewer than 10 steps");
  s.real("dem.energy_growth_limit")
      .positive()
      .by_default(0.05)
      .describe(
          "stop when the total energy exceeds its largest allowed value by this fraction "
          "(checked only without moving walls or external forces)");
  if (!embedded)
    s.real_list("dem.processors")
        .by_default(std::vector<double>{0, 0, 0})
        .describe(
            "MPI ranks along x, y and z (as LAMMPS's processors command); 0: PETSc decides, with "
            "every rank's part at least a halo wide");
  s.integer("dem.seed")
      .at_least(0)
      .by_default(std::int64_t{1})
      .describe("random seed for placement");

  s.string("domain.wall_material")
      .by_default(std::string(""))
      .describe("material of the domain walls (default: the first material by name)");
  for (const char axis : {'x', 'y', 'z'})
    s.string(fmt::format("domain.wall_material_{}", axis))
        .by_default(std::string(""))
        .describe(fmt::format(
            "material of the two domain walls normal to {} (default: domain.wall_material){}", axis,
            axis == 'y' ? "; a quasi-2D bed's front and back plates" : ""));
  if (!embedded) {
    s.real_list("domain.lower").with_unit("m").describe("lower corner of the domain");
    s.real_list("domain.upper").with_unit("m").describe("upper corner of the domain");
    s.string("domain.periodic")
        .by_default(std::string(""))
        .describe("periodic directions, e.g. \"xy\" (none by default)");
    s.boolean("domain.walls").by_default(true).describe("walls on the non-periodic sides");

    s.real("output.interval")
        .with_unit("s")
        .at_least(0)
        .by_default(0.0)
        .describe("time between particle snapshots (0: first and last only)");
    s.real("output.energy_interval")
        .with_unit("s")
        .at_least(0)
        .by_default(0.0)
        .describe("time between lines of energies.csv (0: every 1% of the run)");
    s.real("output.checkpoint_interval")
        .with_unit("s")
        .at_least(0)
        .by_default(0.0)
        .describe("time between checkpoints (0: at the end only)");
    declare_wall_clock_checkpoints(s);
  }

  for (const auto& m : file.instances("materials")) {
    const std::string p = "materials." + m + ".";
    s.real(p + "youngs_modulus").with_unit("Pa").positive().describe("Young's modulus");
    s.real(p + "poisson_ratio").at_least(-1).at_most(0.5).describe("Poisson's ratio");
    s.real(p + "restitution").positive().at_most(1).describe("coefficient of restitution");
    s.real(p + "friction").at_least(0).describe("Coulomb friction coefficient");
  }
  for (const auto& t : file.instances("types")) {
    const std::string p = "types." + t + ".";
    declare_shape_keys(s, file, p + "shape");
    s.string(p + "material").describe("name of a [materials.NAME] block");
    s.real(p + "density").with_unit("kg/m^3").positive().describe("particle density");
    s.integer(p + "spheres")
        .at_least(1)
        .at_most(512)
        .by_default(std::int64_t{8})
        .describe("spheres in the multi-sphere filling (a sphere is always one)");
    s.integer(p + "count").at_least(0).by_default(std::int64_t{0}).describe("particles to place");
    s.string(p + "placement")
        .one_of({"random", "lattice", "file"})
        .by_default(std::string("random"))
        .describe("random non-overlapping insertion, a cubic lattice, or positions from a file");
    s.real_list(p + "region_lower")
        .with_unit("m")
        .by_default(std::vector<double>{})
        .describe("lower corner of the placement region (default: the domain)");
    s.real_list(p + "region_upper")
        .with_unit("m")
        .by_default(std::vector<double>{})
        .describe("upper corner of the placement region (default: the domain)");
    s.string(p + "file")
        .by_default(std::string(""))
        .describe("CSV of x,y,z[,vx,vy,vz] per line for placement = \"file\"");
    s.real(p + "lattice_spacing")
        .with_unit("m")
        .at_least(0)
        .by_default(0.0)
        .describe(
            "centre distance on the lattice (0: particles just apart); aligned particles: the "
            "least distance along each axis, at least their extent along it");
    s.real(p + "lattice_jitter")
        .at_least(0)
        .at_most(1)
        .by_default(0.0)
        .describe(
            "each particle moved at random from its lattice site, along each axis by up to this "
            "fraction of half the gap its neighbours leave (0: the exact lattice; 1: neighbours "
            "may just touch); drawn from dem.seed, so that seeds give other placements");
    s.real_list(p + "velocity").with_unit("m/s").by_default(zero3()).describe("initial velocity");
    s.string(p + "orientation")
        .one_of({"random", "aligned"})
        .by_default(std::string("random"))
        .describe("initial orientations");
  }
  for (const auto& w : file.instances("walls")) {
    const std::string p = "walls." + w + ".";
    s.real_list(p + "point").with_unit("m").describe("a point of the plane");
    s.real_list(p + "normal").describe("normal pointing into the domain");
    s.real_list(p + "velocity")
        .with_unit("m/s")
        .by_default(zero3())
        .describe("prescribed velocity");
    s.string(p + "material").describe("name of a [materials.NAME] block");
    s.real_list(p + "extent")
        .with_unit("m")
        .by_default(std::vector<double>{})
        .describe(
            "side lengths [along edge, across] of a rectangle centred on point (default: "
            "an infinite plane)");
    s.real_list(p + "edge")
        .by_default(std::vector<double>{})
        .describe("direction of the rectangle's first side (projected into the plane)");
    s.real(p + "remove_at")
        .with_unit("s")
        .at_least(0)
        .by_default(0.0)
        .describe("time at which the wall is taken away, e.g. a hopper's shutter (0: never)");
  }
}

DemRun build_dem(const Case& c, const CaseFile& file,
                 const std::optional<DemEmbedding>& embedding) {
  DemRun run;
  // Materials by name.
  const auto material_names = file.instances("materials");
  if (material_names.empty()) c.fail("materials", "at least one [materials.NAME] block is needed");
  std::vector<Material> materials;
  for (const auto& m : material_names) {
    const std::string p = "materials." + m + ".";
    materials.push_back({c.real(p + "youngs_modulus"), c.real(p + "poisson_ratio"),
                         c.real(p + "restitution"), c.real(p + "friction")});
    validate(materials.back(), c.where(p + "poisson_ratio") + ": materials." + m);
  }
  auto material_index = [&](const std::string& key) {
    const std::string& name = c.string(key);
    const auto it = std::find(material_names.begin(), material_names.end(), name);
    if (it == material_names.end()) {
      std::string known;
      for (const auto& n : material_names) known += (known.empty() ? "" : ", ") + n;
      c.fail(key, "unknown material \"" + name + "\"; the materials are " + known);
    }
    return int(it - material_names.begin());
  };

  Domain domain;
  if (embedding) {
    domain = embedding->domain;
  } else {
    domain = {c.vec3("domain.lower"), c.vec3("domain.upper"), {false, false, false}};
    if ((domain.upper - domain.lower).minCoeff() <= 0)
      c.fail("domain.upper", "must exceed domain.lower in every direction");
    for (char ch : c.string("domain.periodic")) {
      if (ch < 'x' || ch > 'z') c.fail("domain.periodic", "expected letters among x, y, z");
      domain.periodic[ch - 'x'] = true;
    }
  }

  // Types: shapes, fillings and true mass properties.
  std::vector<ParticleType> types;
  run.type_names = file.instances("types");
  if (run.type_names.empty()) c.fail("types", "at least one [types.NAME] block is needed");
  for (const auto& t : run.type_names) {
    const std::string p = "types." + t + ".";
    const ShapePtr shape = make_shape(c, p + "shape");
    types.push_back(make_particle_type(t, *shape, int(c.integer(p + "spheres")),
                                       c.real(p + "density"), material_index(p + "material")));
  }

  std::vector<Wall> walls;
  if (embedding || c.boolean("domain.walls")) {
    const int material =
        c.string("domain.wall_material").empty() ? 0 : material_index("domain.wall_material");
    std::array<int, 3> materials{material, material, material};
    for (int d = 0; d < 3; ++d) {
      const std::string key = fmt::format("domain.wall_material_{}", "xyz"[d]);
      if (!c.string(key).empty()) materials[d] = material_index(key);
    }
    walls = box_walls(domain.lower, domain.upper, domain.periodic, materials);
  }
  for (const auto& w : file.instances("walls")) {
    const std::string p = "walls." + w + ".";
    const Vec3 normal = c.vec3(p + "normal");
    if (normal.norm() == 0) c.fail(p + "normal", "must not be zero");
    const auto extent = c.real_list(p + "extent");
    Wall wall{w, c.vec3(p + "point"), normal.normalized(), c.vec3(p + "velocity"),
              material_index(p + "material")};
    if (!extent.empty()) {
      if (extent.size() != 2 || !(extent[0] > 0) || !(extent[1] > 0))
        c.fail(p + "extent", "expected two positive side lengths");
      if (c.real_list(p + "edge").empty())
        c.fail(p + "edge", "a rectangle needs the direction of its first side");
      const Vec3 edge = c.vec3(p + "edge");
      const Vec3 in_plane = edge - edge.dot(wall.normal) * wall.normal;
      if (in_plane.norm() < 1e-9 * edge.norm() || edge.norm() == 0)
        c.fail(p + "edge", "must not be zero or along the normal");
      const Vec3 velocity = wall.velocity;
      wall = make_rectangle(w, wall.point, wall.normal, edge, extent[0], extent[1], wall.material);
      wall.velocity = velocity;
    }
    if (c.real(p + "remove_at") > 0) wall.removed_at = c.real(p + "remove_at");
    if (wall.bounded() && c.string("dem.wall_contacts") == "hard")
      c.fail(p + "extent", "hard walls (dem.wall_contacts = \"hard\") are unbounded planes");
    walls.push_back(wall);
  }

  DemSettings settings;
  settings.time_step = c.real("dem.time_step");
  int sub_steps = 1;
  if (embedding) {
    // Whole sub-steps of the fluid's step, each at most dem.time_step and a fraction of the
    // shortest Stokes response time m / (3 pi mu d_eq) (the drag is explicit in the DEM).
    double largest = embedding->time_step;
    if (settings.time_step > 0) largest = std::min(largest, settings.time_step);
    run.response_time = std::numeric_limits<double>::infinity();
    for (const ParticleType& t : types)
      if (embedding->fluid_viscosity > 0) {
        const double d_eq = std::cbrt(6 * t.mass / (pi * t.density));
        run.response_time =
            std::min(run.response_time, t.mass / (3 * pi * embedding->fluid_viscosity * d_eq));
      }
    largest = std::min(largest, run.response_time / embedding->steps_per_response_time);
    sub_steps = int(std::ceil(embedding->time_step / largest * (1 - 1e-12)));
    settings.time_step = embedding->time_step / sub_steps;
    settings.particle_collisions = embedding->particle_collisions;
  }
  settings.gravity = c.vec3("dem.gravity");
  settings.hard_walls = c.string("dem.wall_contacts") == "hard";
  settings.hard_particle_collisions = c.string("dem.particle_contacts") == "hard";
  settings.skin = c.real("dem.skin");
  if (settings.hard_particle_collisions && settings.particle_collisions && settings.skin == 0) {
    // Hard collisions look a step ahead: a skin of four steps' travel at twice the expected
    // speed leaves a rebuild every step or two at worst (the run stops if a particle outruns it).
    const double g = settings.gravity.norm();
    const double drop =
        g > 0 ? std::abs((domain.upper - domain.lower).dot(settings.gravity / g)) : 0;
    const double speed = std::max({c.real("dem.impact_speed"), std::sqrt(2 * g * drop), 0.1,
                                   embedding ? embedding->speed : 0.0});
    settings.skin = 4 * speed * settings.time_step;
  }
  run.system = std::make_unique<DemSystem>(
      types, materials, walls, domain, make_normal_model(c.string("dem.normal_model")),
      make_rotation_integrator(c.string("dem.integrator")), settings);
  DemSystem& system = *run.system;

  // Placement, type by type, none overlapping another.
  Placement placement(types, std::uint64_t(c.integer("dem.seed")));
  double fastest = 0;
  for (std::size_t k = 0; k < types.size(); ++k)
    fastest = std::max(fastest, placement.place(c, "types." + run.type_names[k] + ".", int(k),
                                                domain, system.particles));
  // Every rank placed every particle (the same, from the same seed); each keeps its own.
  if (embedding) {
    system.distribute(embedding->decomposition(system.halo()));
  } else {
    const std::vector<double>& processors = c.real_list("dem.processors");
    std::array<int, 3> layout{0, 0, 0};
    for (std::size_t k = 0; k < processors.size(); ++k) {
      if (processors.size() != 3 || processors[k] < 0 || processors[k] != std::floor(processors[k]))
        c.fail("dem.processors", "give three whole numbers of ranks (0: PETSc decides)");
      layout[k] = int(processors[k]);
    }
    int ranks;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (layout[0] * layout[1] * layout[2] != 0 && layout[0] * layout[1] * layout[2] != ranks)
      c.fail("dem.processors", fmt::format("{} x {} x {} ranks, but the run has {}", layout[0],
                                           layout[1], layout[2], ranks));
    try {
      system.distribute(
          Decomposition::with_min_width(MPI_COMM_WORLD, domain, system.halo(), layout));
    } catch (const InputError& e) {
      c.fail("dem.processors", e.what());
    }
  }
  // Time-step check against the stiffest pair (issue 3: at least 10 steps per contact).
  run.impact_speed = c.real("dem.impact_speed");
  if (run.impact_speed == 0) {
    const double g = settings.gravity.norm();
    const double drop =
        g > 0 ? std::abs((domain.upper - domain.lower).dot(settings.gravity / g)) : 0;
    run.impact_speed =
        std::max({fastest, std::sqrt(2 * g * drop), 0.1, embedding ? embedding->speed : 0.0});
  }
  run.steps_per_contact = system.steps_per_contact(run.impact_speed);
  run.steps_per_rayleigh = system.steps_per_rayleigh_time();
  double resolved = std::min(run.steps_per_contact, run.steps_per_rayleigh);
  if (embedding && c.real("dem.time_step") == 0 && resolved < 10) {
    // More sub-steps: as many as a contact needs.
    const int more = int(std::ceil(10 / resolved * (1 + 1e-9)));
    sub_steps *= more;
    settings.time_step /= more;
    system.set_time_step(settings.time_step);
    run.steps_per_contact *= more;
    run.steps_per_rayleigh *= more;
    resolved *= more;
  }
  run.sub_steps = sub_steps;
  if (resolved < 10 && !c.boolean("dem.force_time_step"))
    c.fail(
        "dem.time_step",
        fmt::format("a contact lasts only {:.3g} steps (Hertz contact at {:.3g} m/s: {:.3g} steps, "
                    "Rayleigh time: {:.3g} steps); use a time step of at most {:.3g} s, or set "
                    "dem.force_time_step = true",
                    resolved, run.impact_speed, run.steps_per_contact, run.steps_per_rayleigh,
                    settings.time_step * resolved / 10));

  system.initialise();

  run.energy_growth_limit = c.real("dem.energy_growth_limit");
  if (embedding) return run;
  run.end_time = c.real("dem.end_time");
  run.output_interval = c.real("output.interval");
  run.energy_interval =
      c.real("output.energy_interval") > 0 ? c.real("output.energy_interval") : run.end_time / 100;
  run.checkpoint_interval = c.real("output.checkpoint_interval");
  return run;
}

}  // namespace shapeflow::dem

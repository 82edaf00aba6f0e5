#include "coupling/particle_case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "correlations/correlation.hpp"
#include "correlations/voidage/voidage_law.hpp"
#include "coupling/forces/correlation_loads.hpp"
#include "coupling/forces/forces_only.hpp"
#include "coupling/forces/jeffery_loads.hpp"

namespace shapeflow::coupling {

bool has_particles(const CaseFile& file) {
  return !file.instances("types").empty();
}

void declare_coupled_particle_keys(Schema& s, const CaseFile& file, bool volume_averaged) {
  dem::declare_dem_keys(s, file, true);
  s.string("coupling.mode")
      .one_of(coupling_mode_names())
      .by_default(std::string(volume_averaged ? "four-way" : "one-way"))
      .describe(
          "one-way, two-way (the particles' reaction on the fluid) or four-way (and "
          "particle collisions)");
  s.string("coupling.interpolation")
      .one_of(interpolation_names())
      .by_default(std::string(volume_averaged ? "trilinear" : "triquadratic"))
      .describe(
          "fluid velocity, vorticity and pressure gradient at the particles (triquadratic: "
          "the paper's eq 20; trilinear for cells wider than the particles, where the "
          "voidage's field is as smooth as the kernel)");
  if (volume_averaged)
    s.string("coupling.voidage_law")
        .one_of(correlations::voidage_law_names())
        .by_default(std::string("di-felice1994"))
        .describe(
            "the single-particle drag's correction for its neighbours (Di Felice 1994: eps^(2 - "
            "chi) over the correlation's drag at the interstitial slip; Beetstra 2007, Tenneti "
            "2011, Ergun/Wen-Yu: docs/correlations.md)");
  s.real("coupling.steps_per_response_time")
      .at_least(1)
      .by_default(20.0)
      .describe(
          "the fluid's loads are evaluated (and the DEM steps) at least this often per "
          "Stokes response time of the particles (explicit drag, first order: a relaxing "
          "velocity is off by about 0.2 / this, 1% at 20)");
  for (const auto& t : file.instances("types")) {
    const std::string p = "types." + t + ".";
    s.string(p + "correlation")
        .by_default(std::string("auto"))
        .describe(
            "C_D, C_L, C_T, C_R source: a built-in, a table file, or auto (the nearest "
            "built-in for the shape)");
    s.string(p + "torque")
        .one_of({"auto", "correlation", "pitching", "jeffery", "none"})
        .by_default(std::string("auto"))
        .describe(
            "hydrodynamic torque: the correlation's pitching and rotational torques, its "
            "pitching torque alone, Jeffery's (spheroids in Stokes flow), or none; auto: "
            "correlation when the source has C_R, else pitching");
  }
}

namespace {

// The nearest built-in for a type's shape, or the named source.
std::string correlation_source(const Case& c, const std::string& type) {
  const std::string p = "types." + type + ".";
  const std::string& named = c.string(p + "correlation");
  if (named != "auto") return named;
  const std::string& kind = c.string(p + "shape.kind");
  if (kind == "sphere") return "clift-grace-weber";
  if (kind == "spheroid") {
    const double ar = c.real(p + "shape.aspect_ratio");
    if (ar >= 1 && ar <= 3)
      return std::abs(ar - 1.25) < std::abs(ar - 2.5) ? "zastawny2012/ellipsoid-ar1.25"
                                                      : "zastawny2012/ellipsoid-ar2.5";
    if (ar > 3) return fmt::format("holzer-sommerfeld2008/spheroid-ar{:g}", ar);
  }
  c.fail(p + "correlation", "no built-in correlation for a " + kind +
                                "; name a table from `shapeflow fit` or a "
                                "built-in (`shapeflow correlation list`)");
}

std::shared_ptr<const HydrodynamicModel> make_model(
    const Case& c, const std::string& type, const std::string& source, const dem::ParticleType& t,
    const FluidProperties& fluid, std::shared_ptr<const correlations::VoidageLaw> voidage_law) {
  const std::string p = "types." + type + ".";
  PointParticleShape shape;
  shape.d_eq = std::cbrt(6 * t.mass / (pi * t.density));
  std::shared_ptr<const correlations::Correlation> correlation;
  try {
    correlation = correlations::open_correlation(source);
  } catch (const InputError& e) {
    c.fail(p + "correlation", e.what());
  }
  std::string torque = c.string(p + "torque");
  if (torque == "auto") torque = correlation->has_rotation() ? "correlation" : "pitching";
  std::shared_ptr<const HydrodynamicModel> forces;
  try {
    forces = std::make_shared<CorrelationLoads>(correlation, shape, fluid, torque == "correlation",
                                                voidage_law);
  } catch (const InputError& e) {
    c.fail(p + "torque", e.what());
  }
  if (torque == "none") return std::make_shared<ForcesOnly>(forces);
  if (torque != "jeffery") return forces;
  if (c.string(p + "shape.kind") != "spheroid")
    c.fail(p + "torque", "Jeffery's torque is for spheroids");
  return std::make_shared<JefferyLoads>(forces, shape.d_eq, c.real(p + "shape.aspect_ratio"),
                                        fluid.viscosity);
}

}  // namespace

CoupledParticles build_coupled_particles(const Case& c, const CaseFile& file, CoupledFlow& flow,
                                         double fluid_density, double speed, bool volume_averaged) {
  const flow::StaggeredGrid& grid = flow.grid();
  const CouplingMode mode = coupling_mode(c.string("coupling.mode"));
  dem::DemEmbedding embedding;
  std::array<std::vector<double>, 3> faces;
  for (int d = 0; d < 3; ++d) {
    embedding.domain.lower(d) = grid.axis(d).lower();
    embedding.domain.upper(d) = grid.axis(d).upper();
    embedding.domain.periodic[std::size_t(d)] = grid.periodic(d);
    for (int i = 0; i <= grid.cells(d); ++i) faces[std::size_t(d)].push_back(grid.axis(d).face(i));
  }
  embedding.decomposition = [&](double) {
    return dem::Decomposition::from_dmda(grid.comm(), grid.dm(), embedding.domain, faces);
  };
  embedding.particle_collisions = collides(mode);
  embedding.time_step = flow.settings().time_step;
  embedding.fluid_viscosity = flow.settings().viscosity * fluid_density;
  embedding.speed = speed;
  embedding.steps_per_response_time = c.real("coupling.steps_per_response_time");

  CoupledParticles out;
  out.dem = dem::build_dem(c, file, embedding);
  const FluidProperties fluid{fluid_density, flow.settings().viscosity * fluid_density};
  std::vector<std::shared_ptr<const HydrodynamicModel>> models;
  const auto& types = out.dem.system->types();
  std::shared_ptr<const correlations::VoidageLaw> voidage_law;
  if (volume_averaged)
    voidage_law = correlations::make_voidage_law(c.string("coupling.voidage_law"));
  for (std::size_t k = 0; k < types.size(); ++k) {
    out.correlations.push_back(correlation_source(c, out.dem.type_names[k]));
    models.push_back(make_model(c, out.dem.type_names[k], out.correlations.back(), types[k], fluid,
                                voidage_law));
  }
  out.coupling = std::make_unique<PointParticleCoupling>(
      flow, *out.dem.system, std::move(models), mode,
      make_interpolation(c.string("coupling.interpolation")), fluid_density,
      out.dem.response_time / embedding.steps_per_response_time);
  return out;
}

}  // namespace shapeflow::coupling

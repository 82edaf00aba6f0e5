#pragma once
// The particles of a coupled case: the DEM's own sections ([dem], [materials.NAME],
// [types.NAME], [walls.NAME]; docs/dem.md) inside the flow's box and partition, a [coupling]
// section (mode, interpolation) and, per type, where its loads come from:
//   types.NAME.correlation   a built-in or a table from `shapeflow fit` ("auto": the nearest
//                            built-in for the shape: Clift-Grace-Weber for spheres, Zastawny et
//                            al. 2012 for spheroids of aspect ratio up to 3, else
//                            Hoelzer-Sommerfeld at the spheroid's aspect ratio)
//   types.NAME.torque        "correlation" (eqs 12 to 14), "pitching" (eq 12 alone), "jeffery"
//                            (Stokes-regime spheroids), "none", or "auto": correlation when the
//                            source has C_R, else pitching
#include <memory>
#include <string>
#include <vector>

#include "core/input/case_file.hpp"
#include "coupling/point_particle_coupling.hpp"
#include "dem/dem_case.hpp"

namespace shapeflow::coupling {

bool has_particles(const CaseFile& file);
// `volume_averaged` (a dense bed, `shapeflow bed`): four-way and trilinear by default, and the
// drag's voidage law (coupling.voidage_law).
void declare_coupled_particle_keys(Schema& schema, const CaseFile& file,
                                   bool volume_averaged = false);

struct CoupledParticles {
  dem::DemRun dem;
  std::unique_ptr<PointParticleCoupling> coupling;
  std::vector<std::string> correlations;  // per type: the source used
};

// The DEM in the flow's box (walls where the flow has walls) with each rank owning the particles
// in its cells. `speed`: the flow's velocity scale, for the contact time-step check.
CoupledParticles build_coupled_particles(const Case& c, const CaseFile& file, CoupledFlow& flow,
                                         double fluid_density, double speed,
                                         bool volume_averaged = false);

}  // namespace shapeflow::coupling

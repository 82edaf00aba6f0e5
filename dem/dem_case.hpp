#pragma once
// `shapeflow dem` case files: the keys, and the DEM they describe (types, materials, walls,
// placement), with the time-step check against the contact and Rayleigh times.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/input/case_file.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem {

struct DemRun {
  std::unique_ptr<DemSystem> system;
  std::vector<std::string> type_names;
  double end_time = 0;
  double output_interval = 0, checkpoint_interval = 0, energy_interval = 0;
  double impact_speed = 0;
  double energy_growth_limit = 0.05;
  double steps_per_contact = 0, steps_per_rayleigh = 0;
  int sub_steps = 1;  // DEM steps per fluid step in a coupled run
  // The shortest Stokes response time m / (3 pi mu d_eq) of the types in a coupled run.
  double response_time = 0;
};

// A DEM inside a coupled run (coupling/): the flow's box and its partition over the ranks, and
// whether particles collide with each other (four-way coupling) or only with the walls.
struct DemEmbedding {
  Domain domain;
  std::function<Decomposition(double halo)> decomposition;
  bool particle_collisions = true;
  // The fluid's step: the DEM takes whole sub-steps of it (DemRun::sub_steps), each at most
  // dem.time_step, the particles' Stokes time in a fluid of this (dynamic) viscosity over
  // `steps_per_response_time`, and a tenth of a contact.
  double time_step = 0;
  double fluid_viscosity = 0;
  double steps_per_response_time = 10;
  double speed = 0;  // the flow's velocity scale: impacts up to it are resolved
};

// Declares every key, including one block per [materials.NAME], [types.NAME] and [walls.NAME]
// that the file names. Embedded in a coupled run, the domain, the run's length, the rank layout
// and the output come from the coupled case instead, and dem.time_step may be left out.
void declare_dem_keys(Schema& schema, const CaseFile& file, bool embedded = false);

// Builds the system and places the particles. Input errors name the file, line and key.
DemRun build_dem(const Case& c, const CaseFile& file,
                 const std::optional<DemEmbedding>& embedding = std::nullopt);

}  // namespace shapeflow::dem

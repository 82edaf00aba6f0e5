#pragma once
// `shapeflow dem` case files: the keys, and the DEM they describe (types, materials, walls,
// placement), with the time-step check against the contact and Rayleigh times.
#include <memory>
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
};

// Declares every key, including one block per [materials.NAME], [types.NAME] and [walls.NAME]
// that the file names.
void declare_dem_keys(Schema& schema, const CaseFile& file);

// Builds the system and places the particles. Input errors name the file, line and key.
DemRun build_dem(const Case& c, const CaseFile& file);

}  // namespace shapeflow::dem

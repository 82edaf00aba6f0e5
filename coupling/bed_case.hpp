#pragma once
// Fluidized-bed cases (`shapeflow bed`, the [bed], [flow] and [run] sections; the particles'
// sections are the coupled DEM's, coupling/particle_case.hpp): a box of width x, depth y and
// height z, walls on its four sides (no-slip or free-slip for the gas; the DEM's walls always),
// the distributor at z = 0 blowing a uniform superficial velocity upwards, a convective outflow on
// top, gravity along -z on the particles and on the gas. The volume-averaged equations (model A or
// B of Zhou et al. 2010, docs/coupling.md) with the void fraction spread by a kernel wider than a
// cell.
#include <memory>

#include "core/input/case_file.hpp"
#include "coupling/kernel_pressure_gradient.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::coupling {

struct BedSetup {
  std::unique_ptr<flow::StaggeredGrid> grid;
  flow::FlowSettings settings;
  double density = 1;          // of the gas, kg/m^3
  double inflow_velocity = 0;  // superficial, at the distributor, m/s
  double end_time = 0, statistics_start = 0;
  int statistics_every = 1;
  double kernel_half_width = 0, minimum_voidage = 0.2;
  flow::NavierStokes::VolumeAveragedModel model = flow::NavierStokes::VolumeAveragedModel::a;
  PressureForce pressure_force = PressureForce::interpolated;  // model A's
};

void declare_bed_keys(Schema& schema);

// The grid, the gas's settings and the run's times. Input errors name the file, line and key.
BedSetup build_bed(const Case& c, MPI_Comm comm);

}  // namespace shapeflow::coupling

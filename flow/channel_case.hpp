#pragma once
// Plane channel flow cases (`shapeflow channel`, the [channel], [flow] and [run] sections): walls
// at y = 0 and y = 2h, periodic along x (the stream) and z, the wall-normal axis refined to the
// walls by a tanh law, driven at constant mass flux (flow.bulk_velocity) or by the constant mean
// pressure gradient u_tau^2 / h of a chosen friction velocity (flow.friction_velocity), as DNS or
// LES (flow.subgrid). The start is a turbulent-like mean profile with divergence-free
// streamwise vortices and streaks, so that the flow turns turbulent within a few eddy times.
#include <memory>

#include "core/input/case_file.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

struct ChannelSetup {
  std::unique_ptr<StaggeredGrid> grid;
  FlowSettings settings;
  double half_height = 1;
  double density = 1;                 // kg/m^3 (for the particles' loads)
  double bulk_velocity = 0;           // the held mass flux, or 0
  double friction_velocity = 0;       // of the imposed pressure gradient, or 0
  double expected_bulk_velocity = 0;  // U_b (given, or Dean's correlation at that Re_tau)
  double end_time = 0, statistics_start = 0;
  int statistics_every = 1;
  double perturbation = 0.2;  // of U_b
  long seed = 1;
};

void declare_channel_keys(Schema& schema);

// The grid, the solver settings and the run's times. Input errors name the file, line and key.
ChannelSetup build_channel(const Case& c, MPI_Comm comm);

// Dean's (1978) bulk velocity of a turbulent channel at the friction velocity u_tau: from his
// C_f = 0.073 Re_b^(-1/4) (Re_b = 2 h U_b / nu), Re_tau = sqrt(0.073 / 2) Re_b^(7/8) / 2, and
// U_b = Re_b nu / (2 h). The estimate from which the time step and the initial profile are set
// when only the pressure gradient is given (at Re_tau = 180: U_b = 15.4 u_tau; MKM 15.7).
double dean_bulk_velocity(double friction_velocity, double half_height, double viscosity);
// The same law the other way: u_tau = sqrt(C_f / 2) U_b at the bulk velocity U_b.
double dean_friction_velocity(double bulk_velocity, double half_height, double viscosity);

// The initial field: U(y) = (8/7) U_b (d/h)^(1/7) (the 1/7 power law, of bulk velocity U_b; d
// the distance to the nearer wall), plus streamwise vortices v = dpsi/dz, w = -dpsi/dy of a
// stream function vanishing with its slope at the walls, and streaks in u, of amplitude
// `amplitude` U_b with phases from `seed`. The same on any number of ranks.
void set_turbulent_start(NavierStokes& flow, double half_height, double bulk_velocity,
                         double amplitude, long seed);

}  // namespace shapeflow::flow

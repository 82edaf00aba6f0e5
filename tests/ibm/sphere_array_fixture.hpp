// Fixture: a fixed sphere in a periodic box driven by a uniform body force G (a periodic array of
// spheres in Stokes flow):
//  - momentum balance: once steady, the drag on the sphere equals the force on all the fluid in
//    the box, G L^3 (per unit density), whatever the resolution (regression, d/h = 8);
//  - Hasimoto 1959 (J. Fluid Mech. 5:317): F / (6 pi mu a U) = 1 / (1 - 1.7601 c^1/3 + c -
//    1.5593 c^2) with U the superficial velocity and c the solid fraction, good for c <= 0.05;
//    within 2% at d/h = 16 (validation, issue 4).
#pragma once
#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "core/shapes/primitives.hpp"
#include "ibm/direct_forcing.hpp"
#include "periodic_cube.hpp"

namespace shapeflow::ibm {
namespace test {

struct ArrayResult {
  double drag = 0, superficial = 0, balance = 0, passes_per_step = 0;
};

inline ArrayResult sphere_array(int per_diameter, double box, int steps,
                                const ForcingSettings& forcing = {}) {
  const double d = 1, h = d / per_diameter, nu = 1, G = 0.01;
  const flow::StaggeredGrid grid = periodic_cube(PETSC_COMM_WORLD, box, h);
  // Markers retracted by 0.3 h (Breugem 2012).
  ImmersedBody body = ImmersedBody::of(std::make_shared<Sphere>(d / 2), h, 0.3 * h);
  // Stokes flow (Re = U d / nu about 0.015): the forcing enters the implicit viscous solve, so
  // the steady state does not depend on the step, which only the approach to it limits.
  DirectForcing solver(grid,
                       {.viscosity = nu, .time_step = 8 * h * h / nu, .body_force = Vec3(G, 0, 0)},
                       body, "roma3", forcing);
  for (int s = 0; s < steps; ++s) solver.step();
  ArrayResult r;
  r.drag = solver.loads().force.x();
  r.superficial = solver.mean_velocity().x();
  r.balance = G * box * box * box;
  r.passes_per_step = solver.passes_per_step();
  return r;
}

inline double hasimoto(double c) {
  return 1.0 / (1 - 1.7601 * std::cbrt(c) + c - 1.5593 * c * c);
}

}  // namespace test
}  // namespace shapeflow::ibm

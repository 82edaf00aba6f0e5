#pragma once
// Helpers shared by the coupling tests.
#include <array>
#include <memory>
#include <vector>

#include "core/math.hpp"
#include "core/shapes/primitives.hpp"
#include "dem/system.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling::test {

// Whether x lies in this rank's cells (every rank draws the same particles and adds its own).
inline bool in_my_cells(const flow::StaggeredGrid& grid, const Vec3& x) {
  bool mine = true;
  for (int d = 0; d < 3; ++d)
    mine &= x(d) >= grid.axis(d).face(grid.owned().begin[d]) &&
            x(d) < grid.axis(d).face(grid.owned().end[d]);
  return mine;
}

// A column of gas blown upward at `superficial` through its bottom (z) and out of its top,
// periodic sideways: the bed's distributor without the bed case's walls. x and y must be
// periodic axes.
inline flow::StaggeredGrid upward_column(std::array<flow::Axis, 3> axes, double superficial) {
  flow::Boundaries sides = flow::Boundaries::all_periodic();
  sides.side[2][0] = flow::BoundaryCondition::inflow(Vec3(0, 0, superficial));
  sides.side[2][1] = flow::BoundaryCondition::outflow(Vec3(0, 0, superficial));
  return flow::StaggeredGrid(MPI_COMM_WORLD, std::move(axes), sides);
}

inline dem::Domain box_of(const flow::StaggeredGrid& grid) {
  dem::Domain domain;
  for (int d = 0; d < 3; ++d) {
    domain.lower(d) = grid.axis(d).lower();
    domain.upper(d) = grid.axis(d).upper();
    domain.periodic[std::size_t(d)] = grid.periodic(d);
  }
  return domain;
}

// Spheres of one type on every rank of the grid (the same list everywhere), each rank keeping
// those in its cells, with external loads enabled.
inline std::unique_ptr<dem::DemSystem> sphere_system(const flow::StaggeredGrid& grid,
                                                     double diameter, double density, double dt,
                                                     bool collisions, const std::vector<Vec3>& x,
                                                     const std::vector<Vec3>& v,
                                                     const Vec3& gravity = Vec3::Zero(),
                                                     std::vector<dem::Wall> walls = {}) {
  const dem::Material glass{
      .youngs_modulus = 1e6, .poisson_ratio = 0.25, .restitution = 0.9, .friction = 0.3};
  std::vector<dem::ParticleType> types{
      dem::make_particle_type("s", Sphere(diameter / 2), 1, density, 0)};
  dem::DemSettings settings;
  settings.time_step = dt;
  settings.particle_collisions = collisions;
  settings.gravity = gravity;
  const dem::Domain domain = box_of(grid);
  auto s =
      std::make_unique<dem::DemSystem>(types, std::vector<dem::Material>{glass}, std::move(walls),
                                       domain, dem::make_normal_model("hertz_damped"),
                                       dem::make_rotation_integrator("seelen_2016"), settings);
  for (std::size_t i = 0; i < x.size(); ++i) s->particles.add(std::int64_t(i), 0, x[i], v[i]);
  std::array<std::vector<double>, 3> faces;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i <= grid.cells(k); ++i) faces[std::size_t(k)].push_back(grid.axis(k).face(i));
  s->distribute(dem::Decomposition::from_dmda(grid.comm(), grid.dm(), domain, faces));
  s->particles.enable_external_loads();
  s->initialise();
  return s;
}

}  // namespace shapeflow::coupling::test

#pragma once
// Helpers shared by the coupling tests.
#include <array>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/shapes/primitives.hpp"
#include "coupling/kernel_pressure_gradient.hpp"
#include "coupling/void_fraction.hpp"
#include "dem/system.hpp"
#include "flow/navier_stokes.hpp"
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

// Zhou et al. 2010's momentum form, and model A's pressure-gradient force: a test parameter.
struct MomentumForm {
  flow::NavierStokes::VolumeAveragedModel model;
  PressureForce pressure_force = PressureForce::interpolated;
  std::string name() const {
    if (model == flow::NavierStokes::VolumeAveragedModel::b) return "B";
    return pressure_force == PressureForce::kernel ? "A_kernel" : "A";
  }
  friend void PrintTo(const MomentumForm& form, std::ostream* out) { *out << form.name(); }
};

// A column of gas blown upward at `superficial` through its bottom (z) and out of its top,
// periodic sideways: the bed's distributor without the bed case's walls. x and y must be
// periodic axes.
inline flow::StaggeredGrid upward_column(std::array<flow::Axis, 3> axes, double superficial) {
  flow::Boundaries sides = flow::Boundaries::all_periodic();
  sides.side[2][0] = flow::BoundaryCondition::inflow(Vec3(0, 0, superficial));
  sides.side[2][1] = flow::BoundaryCondition::outflow(Vec3(0, 0, superficial));
  return flow::StaggeredGrid(MPI_COMM_WORLD, std::move(axes), sides);
}

// 400 spheres and spheroid clumps (AR 3) at random in a box of `size` from the origin (by
// default the void fraction tests' 80 x 60 x 50 mm), many within a kernel of a side; every rank
// draws the same and visits those in its cells.
struct ParticleScatter {
  dem::ParticleType sphere = dem::make_particle_type("s", Sphere(1e-3), 1, 2500, 0);
  dem::ParticleType rod =
      dem::make_particle_type("rod", Spheroid::from_d_eq(2e-3, 3.0), 8, 2500, 0);
  Vec3 size = Vec3(0.08, 0.06, 0.05);
  double volume = 0;  // of all particles, over all ranks
  // Calls visit(type, x, q) for each particle in this rank's cells (every one if `all`).
  template <class Visit>
  void for_each(const flow::StaggeredGrid& grid, bool all, Visit visit) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(0, 1);
    volume = 0;
    for (int n = 0; n < 400; ++n) {
      const Vec3 x(size.x() * u(random), 0.001 + (size.y() - 0.002) * u(random),
                   size.z() * u(random));
      const Quat q(Eigen::AngleAxisd(6 * u(random), Vec3(u(random), u(random), 1).normalized()));
      const dem::ParticleType& t = n % 4 == 0 ? rod : sphere;
      volume += t.mass / t.density;
      if (all || in_my_cells(grid, x)) visit(t, x, q);
    }
  }
  void add_to(VoidFraction& field, const flow::StaggeredGrid& grid, bool all = false) {
    for_each(grid, all, [&](const dem::ParticleType& t, const Vec3& x, const Quat& q) {
      field.add_particle(t, x, q);
    });
  }
};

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

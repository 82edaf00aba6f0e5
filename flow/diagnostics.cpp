// What NavierStokes reports about its fields: the Courant number and the stability stop, the
// divergence, the energy, the mean velocity and the error against an exact solution.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/runtime/runtime.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "flow/laplacian.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

double NavierStokes::courant_number(Vec3* where) const {
  struct {
    double value;
    int rank;
  } local{0, Runtime::rank(grid_.comm())}, largest{};
  Vec3 at = Vec3::Zero();
  for (int c = 0; c < 3; ++c) {
    OwnedField u(grid_.dm(), velocity_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      const double v = u(n[0], n[1], n[2]);
      // A NaN counts as an infinite Courant number, so that it is found and located too.
      const double courant =
          std::isfinite(v) ? std::abs(v) * settings_.time_step /
                                 grid_.axis(c).width_wrapped(std::min(n[c], grid_.cells(c) - 1))
                           : std::numeric_limits<double>::infinity();
      if (courant > local.value) {
        local.value = courant;
        at = grid_.position(c, n[0], n[1], n[2]);
      }
    });
  }
  MPI_Allreduce(&local, &largest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, grid_.comm());
  if (where) {
    *where = at;
    MPI_Bcast(where->data(), 3, MPI_DOUBLE, largest.rank, grid_.comm());
  }
  return largest.value;
}

// Collective: every rank stops with the same message.
void NavierStokes::check_stability() const {
  Vec3 where;
  const double courant = courant_number(&where);
  if (courant <= settings_.courant_limit) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "step %ld (t = %.6g): %s at (%.4g, %.4g, %.4g); the flow is unstable: reduce the "
                "time step (Courant number below 0.5) or refine the grid",
                steps_, time_,
                std::isfinite(courant) ? ("Courant number " + std::to_string(courant)).c_str()
                                       : "a velocity is not finite",
                where.x(), where.y(), where.z());
  throw Error(text);
}

double viscous_number(const StaggeredGrid& grid, double viscosity, double time_step) {
  double sum = 0;
  for (int d = 0; d < 3; ++d) sum += 1 / std::pow(grid.axis(d).smallest_width(), 2);
  return time_step * viscosity * sum;
}

double NavierStokes::viscous_number() const {
  return flow::viscous_number(grid_, settings_.viscosity, settings_.time_step);
}

double NavierStokes::largest_divergence() const {
  LocalField u0(grid_.dm(), velocity_[0]), u1(grid_.dm(), velocity_[1]),
      u2(grid_.dm(), velocity_[2]);
  LocalField* u[3] = {&u0, &u1, &u2};
  for (int c = 0; c < 3; ++c) fill_boundary_ghosts(c, *u[c]);
  double largest = 0;
  for_owned(grid_, [&](const std::array<int, 3>& n) {
    double div = 0;
    for (int d = 0; d < 3; ++d)
      div += (u[d]->at(shifted(n, d, 1)) - u[d]->at(n)) / grid_.axis(d).width_wrapped(n[d]);
    largest = std::max(largest, std::abs(div));
  });
  double all = 0;
  MPI_Allreduce(&largest, &all, 1, MPI_DOUBLE, MPI_MAX, grid_.comm());
  return all;
}

double NavierStokes::kinetic_energy() const {
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    OwnedField u(grid_.dm(), velocity_[c]), volume(grid_.dm(), volume_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      if (grid_.boundary_face(c, n[c])) return;
      sum += 0.5 * u(n[0], n[1], n[2]) * u(n[0], n[1], n[2]) * volume(n[0], n[1], n[2]);
    });
  }
  double all = 0;
  MPI_Allreduce(&sum, &all, 1, MPI_DOUBLE, MPI_SUM, grid_.comm());
  return all;
}

Vec3 NavierStokes::mean_velocity() const {
  double local[4] = {0, 0, 0, 0}, all[4];
  for (int c = 0; c < 3; ++c) {
    OwnedField u(grid_.dm(), velocity_[c]), volume(grid_.dm(), volume_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      if (grid_.boundary_face(c, n[c])) return;
      local[c] += u(n[0], n[1], n[2]) * volume(n[0], n[1], n[2]);
    });
  }
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, grid_.comm());
  const double total = grid_.axis(0).length() * grid_.axis(1).length() * grid_.axis(2).length();
  return Vec3(all[0], all[1], all[2]) / total;
}

double NavierStokes::largest_error(const std::function<Vec3(const Vec3&)>& exact) const {
  double largest = 0;
  for (int c = 0; c < 3; ++c) {
    OwnedField u(grid_.dm(), velocity_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      const double e = u(n[0], n[1], n[2]) - exact(grid_.position(c, n[0], n[1], n[2]))(c);
      largest = std::max(largest, std::abs(e));
    });
  }
  double all = 0;
  MPI_Allreduce(&largest, &all, 1, MPI_DOUBLE, MPI_MAX, grid_.comm());
  return all;
}
}  // namespace shapeflow::flow

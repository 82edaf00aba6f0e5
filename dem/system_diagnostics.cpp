// The DEM system's diagnostics: its energies and momenta, the walls' impulses, the particle that
// carries the most energy (where a run that goes unstable names the place), and the contact and
// Rayleigh time scales against the time step that the stability checks use.
#include <mpi.h>
#include <algorithm>
#include <cmath>

#include "core/math.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem {

Energies DemSystem::energies() const {
  Energies e;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const auto& t = types_[particles.type[p]];
    const Vec3& v = particles.velocity[p];
    const Vec3& w = particles.omega_body[p];
    e.translational += 0.5 * t.mass * v.squaredNorm();
    e.rotational += 0.5 * w.dot(t.inertia.cwiseProduct(w));
    e.potential -= t.mass * settings_.gravity.dot(particles.position[p]);
    e.momentum += t.mass * v;
    const Vec3 spin = t.inertia.cwiseProduct(w);
    e.angular_momentum += particles.position[p].cross(t.mass * v) +
                          (t.is_sphere ? spin : Vec3(particles.orientation[p] * spin));
  }
  e.elastic = elastic_;
  e.particles = long(particles.size());
  e.contacts = contact_halves_;
  if (decomposition_.distributed()) {
    double sums[10] = {e.translational, e.rotational, e.elastic, e.potential};
    for (int k = 0; k < 3; ++k) {
      sums[4 + k] = e.momentum(k);
      sums[7 + k] = e.angular_momentum(k);
    }
    long counts[2] = {e.particles, e.contacts};
    MPI_Allreduce(MPI_IN_PLACE, sums, 10, MPI_DOUBLE, MPI_SUM, decomposition_.comm());
    MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_LONG, MPI_SUM, decomposition_.comm());
    e.translational = sums[0];
    e.rotational = sums[1];
    e.elastic = sums[2];
    e.potential = sums[3];
    for (int k = 0; k < 3; ++k) {
      e.momentum(k) = sums[4 + k];
      e.angular_momentum(k) = sums[7 + k];
    }
    e.particles = counts[0];
    e.contacts = counts[1];
  }
  e.contacts /= 2;
  return e;
}

std::vector<Vec3> DemSystem::take_wall_impulses() {
  std::vector<Vec3> impulses = wall_impulses_over_ranks();
  wall_impulse_.assign(walls_.size(), Vec3::Zero());
  return impulses;
}

std::vector<Vec3> DemSystem::wall_impulses_over_ranks() const {
  std::vector<double> sums(3 * walls_.size(), 0.0);
  for (std::size_t w = 0; w < std::min(walls_.size(), wall_impulse_.size()); ++w)
    for (int k = 0; k < 3; ++k) sums[3 * w + std::size_t(k)] = wall_impulse_[w](k);
  if (decomposition_.distributed() && !sums.empty())
    MPI_Allreduce(MPI_IN_PLACE, sums.data(), int(sums.size()), MPI_DOUBLE, MPI_SUM,
                  decomposition_.comm());
  std::vector<Vec3> impulses(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w)
    impulses[w] = Vec3(sums[3 * w], sums[3 * w + 1], sums[3 * w + 2]);
  return impulses;
}

DemSystem::Located DemSystem::most_energetic_particle() const {
  struct {
    double energy;
    int rank;
  } best{-1, decomposition_.rank()};
  std::size_t here = 0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const auto& t = types_[particles.type[p]];
    const double e =
        0.5 * t.mass * particles.velocity[p].squaredNorm() +
        0.5 * particles.omega_body[p].dot(t.inertia.cwiseProduct(particles.omega_body[p]));
    if (e > best.energy) {
      best.energy = e;
      here = p;
    }
  }
  Located found;
  if (particles.size() > 0) found = {particles.id[here], particles.position[here]};
  if (!decomposition_.distributed()) return found;
  MPI_Allreduce(MPI_IN_PLACE, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, decomposition_.comm());
  double data[4] = {double(found.id), found.position.x(), found.position.y(), found.position.z()};
  MPI_Bcast(data, 4, MPI_DOUBLE, best.rank, decomposition_.comm());
  return {std::int64_t(data[0]), Vec3(data[1], data[2], data[3])};
}

bool DemSystem::conserves_energy() const {
  for (const auto& w : walls_)
    if (w.velocity.squaredNorm() > 0) return false;
  // Falling through a periodic direction gains potential energy without bound.
  for (int k = 0; k < 3; ++k)
    if (domain_.periodic[k] && settings_.gravity(k) != 0) return false;
  int loaded = 0;
  for (std::size_t p = 0; p < particles.size() && particles.has_external_loads() && !loaded; ++p)
    loaded = particles.external_force[p].squaredNorm() > 0 ||
             particles.external_torque[p].squaredNorm() > 0;
  if (decomposition_.distributed())
    MPI_Allreduce(MPI_IN_PLACE, &loaded, 1, MPI_INT, MPI_MAX, decomposition_.comm());
  return !loaded;
}

double DemSystem::steps_per_contact(double speed) const {
  double shortest = 1e300;
  auto check = [&](const ParticleType& t, double radius, double mass, int material_b) {
    const PairProperties& pp = pair(t.material, material_b);
    const NormalCoefficients c = normal_->coefficients(pp, radius, mass);
    shortest = std::min(shortest, normal_->contact_duration(c, mass, pp.restitution, speed));
  };
  for (const auto& a : types_) {
    if (settings_.particle_collisions && !settings_.hard_particle_collisions)
      for (const auto& b : types_)
        check(a, effective(a.smallest_radius, b.smallest_radius), effective(a.mass, b.mass),
              b.material);
    if (!settings_.hard_walls)
      for (const auto& w : walls_) check(a, a.smallest_radius, a.mass, w.material);
  }
  return shortest / settings_.time_step;
}

// Rayleigh time T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766) of the smallest sub-sphere.
double DemSystem::steps_per_rayleigh_time() const {
  double shortest = 1e300;
  if (!soft_particles() && settings_.hard_walls) return shortest;  // no contacts
  for (std::size_t k = 0; k < types_.size(); ++k) {
    const Material& m = materials_[types_[k].material];
    shortest = std::min(shortest, pi * types_[k].smallest_radius *
                                      std::sqrt(types_[k].density / m.shear_modulus()) /
                                      (0.1631 * m.poisson_ratio + 0.8766));
  }
  return shortest / settings_.time_step;
}

}  // namespace shapeflow::dem

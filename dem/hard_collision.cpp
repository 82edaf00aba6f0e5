#include "dem/hard_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "dem/rigid_impulse.hpp"

namespace shapeflow::dem {

double time_to_contact(const Vec3& d, const Vec3& w, double reach, double dt) {
  const double inf = std::numeric_limits<double>::infinity();
  const double closing = d.dot(w);  // negative while approaching
  if (closing >= 0) return inf;
  const double gap2 = d.squaredNorm() - reach * reach;
  if (gap2 <= 0) return 0;
  // |w|^2 t^2 + 2 (d.w) t + |d|^2 - reach^2 = 0, the smaller root; no root: they miss.
  const double w2 = w.squaredNorm();
  const double discriminant = closing * closing - w2 * gap2;
  if (discriminant < 0) return inf;
  // The root in the form that does not cancel: gap2 / (-(d.w) + sqrt(...)).
  const double t = gap2 / (-closing + std::sqrt(discriminant));
  return t < dt ? t : inf;
}

double HardCollisions::resolve(const Step& s, const std::vector<NeighbourPair>& pairs) {
  const Particles& p = s.particles;
  candidates_.clear();
  for (const NeighbourPair& pair : pairs) {
    const int a = pair.a, b = pair.b;
    const int i = s.subs.owner[a], j = s.subs.owner[b];
    const Vec3 d = s.periodic ? s.periodic->minimum_image(s.subs.centre[a] - s.subs.centre[b])
                              : Vec3(s.subs.centre[a] - s.subs.centre[b]);
    const Vec3 w = p.velocity[i] + s.omega_world[i].cross(s.subs.arm[a]) - p.velocity[j] -
                   s.omega_world[j].cross(s.subs.arm[b]);
    const double ra = s.subs.radius[a], rb = s.subs.radius[b];
    const double t = time_to_contact(d, w, ra + rb, s.dt);
    if (!std::isfinite(t)) continue;
    // At t the sub-spheres touch at one point; the arms reach it from where the centres of mass
    // are then (the arms turned to first order in t).
    const Vec3 n = (d + t * w).normalized();
    const Vec3 arm_a = s.subs.arm[a] + t * s.omega_world[i].cross(s.subs.arm[a]);
    const Vec3 arm_b = s.subs.arm[b] + t * s.omega_world[j].cross(s.subs.arm[b]);
    Candidate c{p.id[i], p.id[j], s.subs.key[a],  s.subs.key[b], t, i,
                j,       n,       arm_a - ra * n, arm_b + rb * n};
    if (c.first_id > c.second_id) {
      std::swap(c.first_id, c.second_id);
      std::swap(c.first_key, c.second_key);
      std::swap(c.i, c.j);
      std::swap(c.arm_i, c.arm_j);
      c.normal = -c.normal;
    }
    candidates_.push_back(c);
  }
  if (candidates_.empty()) return 0;
  // The earliest contact of each pair of particles, in an order every rank shares.
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& x, const Candidate& y) {
    if (x.first_id != y.first_id) return x.first_id < y.first_id;
    if (x.second_id != y.second_id) return x.second_id < y.second_id;
    if (x.time != y.time) return x.time < y.time;
    // Ties (a symmetric clump) by the sub-spheres' keys, not by the neighbour list's order.
    if (x.first_key != y.first_key) return x.first_key < y.first_key;
    return x.second_key < y.second_key;
  });
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end(),
                                [](const Candidate& x, const Candidate& y) {
                                  return x.first_id == y.first_id && x.second_id == y.second_id;
                                }),
                    candidates_.end());
  // Jacobi: every impulse from the velocities before the step's collisions.
  impulses_.assign(candidates_.size(), 0.0);
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    const Candidate& c = candidates_[k];
    const Vec3 v_rel = p.velocity[c.i] + s.omega_world[c.i].cross(c.arm_i) - p.velocity[c.j] -
                       s.omega_world[c.j].cross(c.arm_j);
    const double approach = v_rel.dot(c.normal);
    if (approach >= 0) continue;  // the contact points separate (a spinning clump)
    const int ti = p.type[c.i], tj = p.type[c.j];
    const double inverse_masses =
        inverse_mass_along(s.types[ti], p.orientation[c.i], c.arm_i, c.normal) +
        inverse_mass_along(s.types[tj], p.orientation[c.j], c.arm_j, c.normal);
    impulses_[k] = restitution_impulse(approach, s.restitution(ti, tj), inverse_masses);
  }
  double collisions = 0;
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    if (impulses_[k] == 0) continue;
    const Candidate& c = candidates_[k];
    const Vec3 impulse = impulses_[k] * c.normal;
    for (const auto& [index, arm, sign] :
         {std::tuple{c.i, c.arm_i, 1.0}, std::tuple{c.j, c.arm_j, -1.0}}) {
      if (std::size_t(index) >= s.locals) continue;  // a ghost: its rank applies its half
      const ParticleType& type = s.types[p.type[index]];
      const Vec3 velocity_before = p.velocity[index];
      apply_impulse(type, p.orientation[index], arm, sign * impulse, s.particles.velocity[index],
                    s.particles.omega_body[index]);
      // As if it had moved at its old velocity until the collision and at the new one after:
      // the step's integration moves it by dt times the new velocity.
      s.particles.position[index] -= c.time * (p.velocity[index] - velocity_before);
      collisions += 0.5;
    }
  }
  total_ += collisions;
  return collisions;
}

}  // namespace shapeflow::dem

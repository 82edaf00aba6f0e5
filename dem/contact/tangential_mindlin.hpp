#pragma once
// Mindlin-Deresiewicz tangential spring with Coulomb's cap (paper section 3.3, corrected):
// K_t = 8 G* sqrt(R* delta_n). Because K_t changes with the overlap, the spring is integrated
// incrementally: the stored force is rotated into the current contact plane keeping its length,
// K_t times this step's tangential displacement is subtracted, and the result is capped at
// mu |F_n|. (Storing the displacement and multiplying by the current K_t would create force
// without tangential motion.)
#include <cmath>

#include "core/math.hpp"
#include "dem/contact/normal_model.hpp"

namespace shapeflow::dem {

inline double mindlin_stiffness(double effective_shear, double effective_radius, double overlap) {
  return 8.0 * effective_shear * std::sqrt(effective_radius * overlap);
}
inline double mindlin_stiffness(double effective_shear, const ContactState& s) {
  return 8.0 * effective_shear * s.root_radius_overlap;
}

// Updates history.tangential_force and returns it: the tangential force on body i, for the unit
// normal n (from j to i), the tangential relative velocity v_t of i against j at the contact, the
// normal force magnitude and the time step. Inline: it runs once per contact per step.
inline Vec3 mindlin_tangential_force(double stiffness, double friction, const Vec3& normal,
                                     const Vec3& tangential_velocity, double normal_force,
                                     double dt, ContactHistory& history) {
  Vec3 force(history.tangential_force[0], history.tangential_force[1], history.tangential_force[2]);
  // Into the current contact plane, keeping the length (squared norms: one root instead of two).
  const double length2 = force.squaredNorm();
  if (length2 > 0) {
    const double along = force.dot(normal);
    force -= along * normal;
    // The length is restored by sqrt(length2 / projected2) = (1 - eps)^(-1/2), eps the share of
    // the squared length the projection removed. In a lasting contact the plane turns little
    // and eps is tiny: there 1 + eps/2 + 3 eps^2/8 is the factor to rounding (the next term,
    // 5 eps^3/16, is below 1e-17 for eps < 1e-6), without a root and a division.
    const double eps = along * along / length2;
    if (eps < 1e-6)
      force *= 1 + eps * (0.5 + 0.375 * eps);
    else if (eps < 1)
      force *= std::sqrt(1 / (1 - eps));
  }
  force -= stiffness * dt * tangential_velocity;
  const double cap = friction * normal_force;
  const double magnitude2 = force.squaredNorm();
  if (magnitude2 > cap * cap) force *= cap / std::sqrt(magnitude2);  // gross sliding
  history.tangential_force[0] = force.x();
  history.tangential_force[1] = force.y();
  history.tangential_force[2] = force.z();
  return force;
}

}  // namespace shapeflow::dem

#pragma once
// Small DEM systems for the contact-law tests: spheres of radius 1 mm against a wall z = 0 or
// against each other, with the given settings (default: no gravity, soft walls).
#include <memory>
#include <string>

#include "core/shapes/primitives.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem::test {

inline constexpr double radius = 1e-3, density = 2500.0;

inline Material glass(double restitution, double friction = 0.0) {
  return {.youngs_modulus = 5e9,
          .poisson_ratio = 0.25,
          .restitution = restitution,
          .friction = friction};
}

inline std::unique_ptr<DemSystem> sphere_system(const Material& material, const std::string& law,
                                                double dt, bool with_wall = true,
                                                DemSettings settings = {}) {
  std::vector<ParticleType> types{make_particle_type("sphere", Sphere(radius), 1, density, 0)};
  Domain domain{Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), {false, false, false}};
  std::vector<Wall> walls;
  if (with_wall) walls.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), 0});
  settings.time_step = dt;
  return std::make_unique<DemSystem>(types, std::vector<Material>{material}, walls, domain,
                                     make_normal_model(law),
                                     make_rotation_integrator("seelen_2016"), settings);
}

// Runs until the contacts have ended (and at least one happened); returns the steps in contact.
inline long run_through_contact(DemSystem& system, long max_steps = 10'000'000) {
  long in_contact = 0;
  for (long n = 0; n < max_steps; ++n) {
    system.step();
    if (system.contacts() > 0)
      ++in_contact;
    else if (in_contact > 0)
      return in_contact;
  }
  return in_contact;
}

}  // namespace shapeflow::dem::test

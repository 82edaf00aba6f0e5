#pragma once
// A particle type: a shape with its true mass properties (not those of its spheres' union), its
// multi-sphere representation for contacts, and its material.
#include <string>
#include <vector>

#include "core/shapes/shape.hpp"
#include "core/shapes/sphere_filling.hpp"

namespace shapeflow::dem {

struct ParticleType {
  std::string name;
  double density = 0;  // kg/m^3
  double mass = 0;
  Vec3 inertia = Vec3::Zero();  // principal moments, body frame (kg m^2)
  double inverse_mass = 0;      // the integrator multiplies: no division per particle
  Vec3 inverse_inertia = Vec3::Zero();
  std::vector<SubSphere> spheres;  // body frame
  double bounding_radius = 0;      // of the spheres about the centre of mass
  double smallest_radius = 0;
  int material = 0;
  bool is_sphere = false;  // one sphere at the centre: no orientation work
};

// `spheres` is the size of the filling (a sphere shape is always one sphere).
ParticleType make_particle_type(const std::string& name, const Shape& shape, int spheres,
                                double density, int material);

}  // namespace shapeflow::dem

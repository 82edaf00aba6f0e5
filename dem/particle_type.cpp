#include "dem/particle_type.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace shapeflow::dem {

ParticleType make_particle_type(const std::string& name, const Shape& shape, int spheres,
                                double density, int material) {
  ParticleType t;
  t.name = name;
  t.material = material;
  const MassProperties m = shape.mass_properties();
  t.density = density;
  t.mass = density * m.volume;
  const Mat3 inertia = density * m.inertia_per_density;
  // Our shapes sit in their principal frame; check rather than assume.
  const double off_diagonal = inertia.norm() - inertia.diagonal().norm();
  if (off_diagonal > 1e-9 * inertia.norm())
    throw Error("particle type " + name + ": the shape's axes are not principal axes");
  t.inertia = inertia.diagonal();
  t.inverse_mass = 1.0 / t.mass;
  t.inverse_inertia = t.inertia.cwiseInverse();
  t.is_sphere = shape.kind() == "sphere";
  t.spheres = t.is_sphere ? std::vector<SubSphere>{{Vec3::Zero(), 0.5 * m.d_eq()}}
                          : fill_with_spheres(shape, spheres);
  t.smallest_radius = t.spheres.front().radius;
  for (const auto& s : t.spheres) {
    t.bounding_radius = std::max(t.bounding_radius, s.centre.norm() + s.radius);
    t.smallest_radius = std::min(t.smallest_radius, s.radius);
  }
  return t;
}

}  // namespace shapeflow::dem

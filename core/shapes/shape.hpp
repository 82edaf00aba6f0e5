#pragma once
// A particle shape in its body frame: centre of mass at the origin, principal axes along x, y, z,
// and for an axisymmetric shape the symmetry axis along z (design conventions).
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow {

struct MassProperties {
  double volume = 0;
  double area = 0;
  Vec3 centre_of_mass = Vec3::Zero();
  Mat3 inertia_per_density = Mat3::Zero();  // about the centre of mass; times rho gives kg m^2

  double d_eq() const { return volume_equivalent_diameter(volume); }
  double sphericity() const { return shapeflow::sphericity(volume, area); }
};

// IBM surface markers: quasi-uniform points with the area each stands for (weights sum to the
// body's exact area) and the outward normal there.
struct SurfaceMarkers {
  std::vector<Vec3> position;
  std::vector<Vec3> normal;
  std::vector<double> area;
  std::size_t size() const { return position.size(); }
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual std::string kind() const = 0;
  // The dimensions that define it, named ("radius", "semi_axis_polar", ...), in metres.
  virtual std::vector<std::pair<std::string, double>> dimensions() const = 0;
  // Closed forms for the primitives, surface integrals for meshes.
  virtual MassProperties mass_properties() const = 0;
  // Negative inside, zero on the surface, positive outside (exact Euclidean distance).
  virtual double signed_distance(const Vec3& x) const = 0;
  // Half of the axis-aligned bounding box, which is centred on the origin for our shapes.
  virtual Vec3 half_extent() const = 0;
  virtual SurfaceMarkers surface_markers(double spacing) const = 0;

  // Cheaper than the distance where an implicit form exists.
  virtual bool contains(const Vec3& x) const { return signed_distance(x) < 0.0; }
};

using ShapePtr = std::unique_ptr<Shape>;

}  // namespace shapeflow

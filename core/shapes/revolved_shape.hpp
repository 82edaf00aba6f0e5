#pragma once
// Shapes of revolution about the body z axis, described by their meridian: a chain of smooth
// segments (r(t), z(t)), t in [0, 1], from the top pole (r = 0) to the bottom pole. The markers and
// the quadrature check of the mass properties need nothing else.
#include <functional>
#include <vector>

#include "core/shapes/shape.hpp"

namespace shapeflow {

struct MeridianSegment {
  std::function<Vec2(double)> point;       // (r, z) at t
  std::function<Vec2(double)> derivative;  // d(r, z)/dt
};

MeridianSegment elliptic_arc(double a, double c, double z_centre, double theta0, double theta1);
MeridianSegment straight_segment(const Vec2& from, const Vec2& to);

class RevolvedShape : public Shape {
 public:
  // Rings of markers along the meridian at arc-length spacing ~h (nodes on every segment end, so a
  // cylinder's rims carry markers); each ring has round(2 pi r / h) markers, staggered from ring to
  // ring, and carries the exact area of its band, so the weights sum to the exact area.
  SurfaceMarkers surface_markers(double spacing) const override;

  // Mass properties by Gauss-Legendre quadrature along the meridian (Pappus-Guldin), independent of
  // the closed forms that mass_properties() returns: the tests compare the two.
  MassProperties quadrature_mass_properties() const;

  virtual std::vector<MeridianSegment> meridian() const = 0;
};

}  // namespace shapeflow

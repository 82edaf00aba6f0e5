#pragma once
// A rigid body immersed in the flow: a core/ shape, its surface markers in the body frame, and
// its pose and motion (centre, orientation quaternion, velocity, angular velocity in the world
// frame), from which the markers' world positions and velocities follow.
#include <memory>

#include "core/math.hpp"
#include "core/shapes/shape.hpp"

namespace shapeflow::ibm {

struct ImmersedBody {
  std::shared_ptr<const Shape> shape;
  SurfaceMarkers markers;  // body frame
  Vec3 centre = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();

  // Markers at `spacing` (about the grid spacing) on the shape, moved inwards along the normal
  // by `retraction` (Breugem 2012: a third of a cell makes the forced body's effective size
  // the true one with the Roma kernel).
  static ImmersedBody of(std::shared_ptr<const Shape> shape, double spacing, double retraction = 0);

  std::size_t size() const { return markers.size(); }
  Vec3 arm(std::size_t l) const { return orientation * markers.position[l]; }
  Vec3 marker_position(std::size_t l) const { return centre + arm(l); }
  Vec3 marker_velocity(std::size_t l) const { return velocity + angular_velocity.cross(arm(l)); }
  bool contains(const Vec3& x) const {
    return shape->contains(orientation.conjugate() * (x - centre));
  }
  // The body's velocity field (rigid motion) at a point.
  Vec3 velocity_at(const Vec3& x) const { return velocity + angular_velocity.cross(x - centre); }
};

}  // namespace shapeflow::ibm

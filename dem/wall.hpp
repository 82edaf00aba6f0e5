#pragma once
// Plane walls: a point, the unit normal pointing into the domain, and a prescribed velocity.
#include <array>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::dem {

struct Wall {
  std::string name;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 velocity = Vec3::Zero();
  int material = 0;

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
};

// The six inward-facing walls of the box [lower, upper]; directions that are periodic get none.
std::vector<Wall> box_walls(const Vec3& lower, const Vec3& upper,
                            const std::array<bool, 3>& periodic, int material);

}  // namespace shapeflow::dem

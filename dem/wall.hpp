#pragma once
// Plane walls: a point, the unit normal pointing into the domain, and a prescribed velocity.
// A wall is either an infinite plane or a rectangle (a plate, e.g. a hopper's side): one-sided over
// its face, with edges that push from every side.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::dem {

struct Wall {
  std::string name;
  Vec3 point = Vec3::Zero();  // a point of the plane; a rectangle's centre
  Vec3 normal = Vec3::UnitZ();
  Vec3 velocity = Vec3::Zero();
  int material = 0;
  // A rectangle spans point + s edge_u + t edge_v, |s| <= half_extent[0], |t| <= half_extent[1].
  Vec3 edge_u = Vec3::Zero();
  Vec3 edge_v = Vec3::Zero();
  std::array<double, 2> half_extent{std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::infinity()};
  double removed_at = std::numeric_limits<double>::infinity();  // time the wall disappears

  bool bounded() const { return half_extent[0] < std::numeric_limits<double>::infinity(); }
  bool present(double time) const { return time < removed_at; }
  // Signed distance from the (unbounded) plane: a lower bound of the distance to the wall.
  double distance(const Vec3& x) const { return (x - point).dot(normal); }
  // Distance from x to the nearest point of the wall, and the unit vector from there to x.
  // Returns false behind the face of a rectangle (it is one-sided there).
  bool nearest(const Vec3& x, double& gap, Vec3& direction) const;
};

// A rectangle of side lengths extent_u (along edge, projected into the plane) and extent_v.
Wall make_rectangle(std::string name, const Vec3& centre, const Vec3& normal, const Vec3& edge,
                    double extent_u, double extent_v, int material);

// The six inward-facing walls of the box [lower, upper]; directions that are periodic get none.
// The two walls normal to direction d are of materials[d].
std::vector<Wall> box_walls(const Vec3& lower, const Vec3& upper,
                            const std::array<bool, 3>& periodic,
                            const std::array<int, 3>& materials);
inline std::vector<Wall> box_walls(const Vec3& lower, const Vec3& upper,
                                   const std::array<bool, 3>& periodic, int material) {
  return box_walls(lower, upper, periodic, {material, material, material});
}

}  // namespace shapeflow::dem

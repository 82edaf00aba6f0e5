#include "dem/wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"

namespace shapeflow::dem {

bool Wall::nearest(const Vec3& x, double& gap, Vec3& direction) const {
  const Vec3 r = x - point;
  const double h = r.dot(normal);
  if (!bounded()) {
    gap = h;
    direction = normal;
    return true;
  }
  const double s = r.dot(edge_u), t = r.dot(edge_v);
  const double sc = std::clamp(s, -half_extent[0], half_extent[0]);
  const double tc = std::clamp(t, -half_extent[1], half_extent[1]);
  if (sc == s && tc == t) {  // over the face: one-sided, as a plane
    gap = h;
    direction = normal;
    return h >= 0;
  }
  // Beside the face: the nearest point is on an edge or a corner, whichever side x is on, so
  // that the force is continuous as a particle rolls over the edge.
  const Vec3 d = r - sc * edge_u - tc * edge_v;
  gap = d.norm();
  if (gap == 0) return false;
  direction = d / gap;
  return true;
}

Wall make_rectangle(std::string name, const Vec3& centre, const Vec3& normal, const Vec3& edge,
                    double extent_u, double extent_v, int material) {
  Wall w{std::move(name), centre, normal.normalized(), Vec3::Zero(), material};
  const Vec3 u = edge - edge.dot(w.normal) * w.normal;
  if (u.norm() < 1e-12 * std::max(edge.norm(), 1e-300))
    throw Error("wall " + w.name + ": its edge direction lies along its normal");
  if (!(extent_u > 0) || !(extent_v > 0))
    throw Error("wall " + w.name + ": a rectangle needs two positive side lengths");
  w.edge_u = u.normalized();
  w.edge_v = w.normal.cross(w.edge_u);
  w.half_extent = {0.5 * extent_u, 0.5 * extent_v};
  return w;
}

std::vector<Wall> box_walls(const Vec3& lower, const Vec3& upper,
                            const std::array<bool, 3>& periodic,
                            const std::array<int, 3>& materials) {
  static const char* names[3][2] = {
      {"x_lower", "x_upper"}, {"y_lower", "y_upper"}, {"z_lower", "z_upper"}};
  std::vector<Wall> walls;
  for (int d = 0; d < 3; ++d) {
    if (periodic[d]) continue;
    Wall low{names[d][0], lower, Vec3::Unit(d), Vec3::Zero(), materials[d]};
    Wall high{names[d][1], upper, -Vec3::Unit(d), Vec3::Zero(), materials[d]};
    walls.push_back(low);
    walls.push_back(high);
  }
  return walls;
}

}  // namespace shapeflow::dem

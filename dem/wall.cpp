#include "dem/wall.hpp"

#include <array>

namespace shapeflow::dem {

std::vector<Wall> box_walls(const Vec3& lower, const Vec3& upper,
                            const std::array<bool, 3>& periodic, int material) {
  static const char* names[3][2] = {
      {"x_lower", "x_upper"}, {"y_lower", "y_upper"}, {"z_lower", "z_upper"}};
  std::vector<Wall> walls;
  for (int d = 0; d < 3; ++d) {
    if (periodic[d]) continue;
    Wall low{names[d][0], lower, Vec3::Unit(d), Vec3::Zero(), material};
    Wall high{names[d][1], upper, -Vec3::Unit(d), Vec3::Zero(), material};
    walls.push_back(low);
    walls.push_back(high);
  }
  return walls;
}

}  // namespace shapeflow::dem

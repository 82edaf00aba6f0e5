#pragma once
// The DEM domain: a box, periodic or not in each direction.
#include <array>
#include <cmath>

#include "core/math.hpp"

namespace shapeflow::dem {

struct Domain {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return upper - lower; }
  // The shortest image of a separation vector.
  Vec3 minimum_image(Vec3 d) const {
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) d(k) -= length()(k) * std::round(d(k) / length()(k));
    return d;
  }
  // A position brought back into the box along periodic directions.
  Vec3 wrap(Vec3 x) const {
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) x(k) -= length()(k) * std::floor((x(k) - lower(k)) / length()(k));
    return x;
  }
};

}  // namespace shapeflow::dem

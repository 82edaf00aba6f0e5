#include "flow/boundary.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/input/did_you_mean.hpp"

namespace shapeflow::flow {

std::vector<std::string> boundary_kind_names() {
  return {"periodic", "wall", "slip", "inflow", "outflow"};
}

BoundaryKind boundary_kind(const std::string& name) {
  const auto names = boundary_kind_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return BoundaryKind(k);
  throw_unknown_name("boundary condition", name, names);
}

std::string name_of(BoundaryKind kind) {
  return boundary_kind_names()[std::size_t(kind)];
}

void Boundaries::validate() const {
  static const char* axis = "xyz";
  for (int d = 0; d < 3; ++d) {
    const bool low = side[d][0].kind == BoundaryKind::periodic;
    const bool high = side[d][1].kind == BoundaryKind::periodic;
    if (low != high)
      throw InputError(std::string("boundary ") + axis[d] +
                       ": periodic must be set on both sides of a direction");
    for (int s = 0; s < 2; ++s) {
      const auto& b = side[d][s];
      if ((b.kind == BoundaryKind::wall || b.kind == BoundaryKind::slip) &&
          (b.velocity(d) != 0 || b.profile))
        throw InputError(std::string("boundary ") + axis[d] + (s ? "_upper" : "_lower") +
                         ": a wall or slip side cannot move along its normal (nor take a profile)");
    }
  }
}

Boundaries Boundaries::all_periodic() {
  Boundaries b;
  for (auto& d : b.side)
    for (auto& s : d) s.kind = BoundaryKind::periodic;
  return b;
}

}  // namespace shapeflow::flow

#pragma once
// Boundary conditions on the six sides of the box, chosen by name:
//   periodic  both sides of a direction (the grid wraps),
//   wall      no slip, with the wall's velocity (tangential motion makes Couette flow),
//   slip      free slip: no normal velocity, no tangential stress,
//   inflow    the velocity given (uniform),
//   outflow   convective outflow d(u)/dt + U_c d(u)/dn = 0 for the normal velocity, no
//             tangential stress, the outflow rescaled so that the mass leaving equals the mass
//             entering.
// On the staggered grid the normal velocity lives on the boundary face and is prescribed there;
// a tangential velocity lives half a cell inside and sees the side as a Dirichlet value (wall,
// inflow) or a zero gradient (slip, outflow).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::flow {

enum class BoundaryKind { periodic, wall, slip, inflow, outflow };

std::vector<std::string> boundary_kind_names();
BoundaryKind boundary_kind(const std::string& name);  // throws, listing the known names
std::string name_of(BoundaryKind kind);

struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::wall;
  Vec3 velocity = Vec3::Zero();  // wall velocity or inflow velocity
  // A profiled inflow (or wall velocity) as a function of the position on the side; it replaces
  // `velocity` where set.
  std::function<Vec3(const Vec3&)> profile;

  Vec3 value_at(const Vec3& x) const { return profile ? profile(x) : velocity; }

  static BoundaryCondition wall(const Vec3& v = Vec3::Zero()) {
    return {BoundaryKind::wall, v, {}};
  }
  static BoundaryCondition slip() { return {BoundaryKind::slip, Vec3::Zero(), {}}; }
  static BoundaryCondition inflow(const Vec3& v) { return {BoundaryKind::inflow, v, {}}; }
  static BoundaryCondition inflow(std::function<Vec3(const Vec3&)> profile) {
    return {BoundaryKind::inflow, Vec3::Zero(), std::move(profile)};
  }
  // `initial`: the normal velocity the outflow starts from.
  static BoundaryCondition outflow(const Vec3& initial) {
    return {BoundaryKind::outflow, initial, {}};
  }

  // Whether a tangential velocity takes the side's value (else its gradient vanishes).
  bool tangential_dirichlet() const {
    return kind == BoundaryKind::wall || kind == BoundaryKind::inflow;
  }
};

struct Boundaries {
  // side[d][0] is the lower side of direction d, side[d][1] the upper.
  std::array<std::array<BoundaryCondition, 2>, 3> side;

  bool periodic(int d) const { return side[d][0].kind == BoundaryKind::periodic; }
  // The normal velocity prescribed on a side at x (outflow: its initial value).
  double normal_velocity(int d, int s, const Vec3& x) const { return side[d][s].value_at(x)(d); }
  // Throws if a direction is periodic on one side only, or a wall moves through itself.
  void validate() const;

  static Boundaries all_periodic();
};

}  // namespace shapeflow::flow

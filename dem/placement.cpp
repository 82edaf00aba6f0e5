#include "dem/placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace shapeflow::dem {

Quat random_orientation(std::mt19937_64& random) {
  std::uniform_real_distribution<double> u(0, 1);
  const double u1 = u(random), u2 = 2 * pi * u(random), u3 = 2 * pi * u(random);
  return Quat(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
              std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
}

Placement::Placement(const std::vector<ParticleType>& types, std::uint64_t seed)
    : types_(types), random_(seed) {
  double largest = 0;
  for (const auto& t : types) largest = std::max(largest, t.bounding_radius);
  cell_size_ = 2 * largest;
}

std::array<long, 3> Placement::cell(const Vec3& x) const {
  return {long(std::floor(x.x() / cell_size_)), long(std::floor(x.y() / cell_size_)),
          long(std::floor(x.z() / cell_size_))};
}

// Overlap with any placed particle, looked up in the neighbouring cells only (O(1) per test).
bool Placement::free_at(const Vec3& x, double r) const {
  const auto key = cell(x);
  for (long dz = -1; dz <= 1; ++dz)
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find({key[0] + dx, key[1] + dy, key[2] + dz});
        if (it == cells_.end()) continue;
        for (int q : it->second)
          if ((x - placed_[q].x).norm() < r + placed_[q].r) return false;
      }
  return true;
}

void Placement::add(Particles& particles, int type, const Vec3& x, const Vec3& v, bool aligned,
                    double r) {
  particles.add(next_id_++, type, x, v, aligned ? Quat::Identity() : random_orientation(random_));
  cells_[cell(x)].push_back(int(placed_.size()));
  placed_.push_back({x, r});
}

double Placement::place(const Case& c, const std::string& p, int type, const Domain& domain,
                        Particles& particles) {
  const ParticleType& t = types_[type];
  const long count = long(c.integer(p + "count"));
  Vec3 lo = domain.lower, hi = domain.upper;
  if (!c.real_list(p + "region_lower").empty()) lo = c.vec3(p + "region_lower");
  if (!c.real_list(p + "region_upper").empty()) hi = c.vec3(p + "region_upper");
  const Vec3 velocity = c.vec3(p + "velocity");
  // A sphere's orientation is never integrated: it stays the identity.
  const bool aligned = c.string(p + "orientation") == "aligned" || t.is_sphere;
  const double r = t.bounding_radius;
  const std::string how = c.string(p + "placement");

  if (how == "file") {
    const auto path = c.resolve_path(p + "file");
    std::ifstream in(path);
    if (!in) c.fail(p + "file", "cannot open " + path.string());
    std::string line;
    long number = 0;
    double fastest = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0])))
        continue;  // comments and a header line
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream fields(line);
      double x, y, z, vx = velocity.x(), vy = velocity.y(), vz = velocity.z();
      if (!(fields >> x >> y >> z))
        throw InputError(fmt::format("{}:{}: expected x, y, z", path.string(), number));
      fields >> vx >> vy >> vz;
      add(particles, type, {x, y, z}, {vx, vy, vz}, aligned, r);
      fastest = std::max(fastest, Vec3(vx, vy, vz).norm());
    }
    return fastest;
  }

  if (how == "lattice") {
    // Randomly turned particles need their bounding sphere's room; aligned ones only their
    // spheres' extent along each axis (a column of upright fibres packs as densely as its width
    // allows), the given spacing then a least distance along every axis.
    const double given = c.real(p + "lattice_spacing");
    Vec3 spacing = Vec3::Constant(given > 0 ? given : 2 * r * 1.001);
    Vec3 extent = Vec3::Constant(r);  // half the room a particle takes along each axis
    if (aligned && !t.is_sphere) {
      extent = Vec3::Zero();
      for (const SubSphere& s : t.spheres)
        extent = extent.cwiseMax(s.centre.cwiseAbs() + Vec3::Constant(s.radius));
      spacing = given > 0 ? spacing.cwiseMax(2 * extent) : Vec3(2 * 1.001 * extent);
    } else if (given > 0 && given < 2 * r) {
      c.fail(p + "lattice_spacing", "is smaller than the particle: they would overlap");
    }
    // Neighbours differ by a whole spacing along some axis, so moving each by at most half the
    // gap along every axis keeps them apart (and a site's particle inside the region).
    const Vec3 reach = c.real(p + "lattice_jitter") * (spacing - 2 * extent).cwiseMax(0.0) / 2;
    std::uniform_real_distribution<double> unit(-1, 1);
    const auto jitter = [&] {
      if (reach.isZero()) return Vec3(Vec3::Zero());  // the exact lattice draws nothing
      return Vec3(reach.x() * unit(random_), reach.y() * unit(random_), reach.z() * unit(random_));
    };
    const Eigen::Vector3i n = ((hi - lo).array() / spacing.array()).floor().cast<int>();
    long made = 0;
    for (int iz = 0; iz < n.z() && made < count; ++iz)
      for (int iy = 0; iy < n.y() && made < count; ++iy)
        for (int ix = 0; ix < n.x() && made < count; ++ix, ++made)
          add(particles, type,
              lo + Vec3(ix + 0.5, iy + 0.5, iz + 0.5).cwiseProduct(spacing) + jitter(), velocity,
              aligned, r);
    if (made < count)
      c.fail(p + "count",
             fmt::format("only {} of {} particles fit on a lattice in the region", made, count));
    return velocity.norm();
  }

  // Random sequential insertion of the bounding spheres.
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 room = (hi - lo).array() - 2 * r;
  if (room.minCoeff() <= 0 && count > 0)
    c.fail(p + "region_upper", "the region is smaller than one particle");
  long made = 0, attempts = 0;
  while (made < count) {
    if (++attempts > 200 * (count + 100))
      c.fail(p + "count", fmt::format("placed only {} of {} particles in the region without "
                                      "overlap; enlarge the region or use placement = \"lattice\"",
                                      made, count));
    const Vec3 x = lo + Vec3::Constant(r) +
                   Vec3(u(random_) * room.x(), u(random_) * room.y(), u(random_) * room.z());
    if (!free_at(x, r)) continue;
    add(particles, type, x, velocity, aligned, r);
    ++made;
  }
  return velocity.norm();
}

}  // namespace shapeflow::dem

#include "coupling/distributor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"

namespace shapeflow::coupling {

namespace {
constexpr double minimum_share = 0.1;  // of the mean inflow, in any cell of the plate
}

DistributorPattern::DistributorPattern(flow::Axis x, flow::Axis y, double velocity,
                                       double nonuniformity, std::uint64_t seed)
    : x_(std::move(x)), y_(std::move(y)), velocity_(velocity), nonuniformity_(nonuniformity) {
  if (!(nonuniformity >= 0 && nonuniformity <= 0.5))
    throw Error(
        fmt::format("the distributor's nonuniformity {} is outside [0, 0.5]", nonuniformity));
  const int nx = x_.cells(), ny = y_.cells();
  z_.assign(std::size_t(nx) * ny, 0.0);
  if (nonuniformity == 0) return;
  // The raw 53 bits of each draw, not std::uniform_real_distribution, whose output the standard
  // leaves to the library: the plate is the same with every compiler.
  std::mt19937_64 draw(seed);
  double area = 0, mean = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double u = double(draw() >> 11) * 0x1.0p-53;
      const double a = x_.width(i) * y_.width(j);
      z_[index(i, j)] = 2 * u - 1;
      area += a;
      mean += a * z_[index(i, j)];
    }
  mean /= area;
  double square = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double& z = z_[index(i, j)];
      z -= mean;
      square += x_.width(i) * y_.width(j) * z * z;
    }
  const double rms = std::sqrt(square / area);
  // One cell (or all cells drawn alike): no pattern has zero mean and unit spread; keep it flat.
  if (!(rms > 0)) {
    std::fill(z_.begin(), z_.end(), 0.0);
    return;
  }
  for (double& z : z_) z /= rms;
  const auto lowest = std::min_element(z_.begin(), z_.end());
  if (1 + nonuniformity * *lowest < minimum_share) {
    const auto at = std::size_t(lowest - z_.begin());
    throw Error(fmt::format(
        "the distributor's pattern (nonuniformity {}, seed {}) leaves cell ({}, {}) of the plate "
        "{:.0f}% of the mean inflow, below {:.0f}%: take a smaller nonuniformity or another seed",
        nonuniformity, seed, at % std::size_t(nx), at / std::size_t(nx),
        100 * (1 + nonuniformity * *lowest), 100 * minimum_share));
  }
}

int DistributorPattern::cell_of(const flow::Axis& axis, double position) const {
  const auto& faces = axis.faces();
  const int i = int(std::upper_bound(faces.begin(), faces.end(), position) - faces.begin()) - 1;
  return std::clamp(i, 0, axis.cells() - 1);
}

double DistributorPattern::velocity_at(double x, double y) const {
  return velocity_ * (1 + nonuniformity_ * z_[index(cell_of(x_, x), cell_of(y_, y))]);
}

flow::BoundaryCondition DistributorPattern::inflow() const {
  flow::BoundaryCondition bc = flow::BoundaryCondition::inflow(Vec3(0, 0, velocity_));
  if (nonuniformity_ > 0)
    bc.profile = [pattern = *this](const Vec3& at) {
      return Vec3(0, 0, pattern.velocity_at(at.x(), at.y()));
    };
  return bc;
}

}  // namespace shapeflow::coupling

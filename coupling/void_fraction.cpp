#include "coupling/void_fraction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace shapeflow::coupling {

namespace {
// The kernel's antiderivative on [-1, 1], constant outside.
double cumulative(double s) {
  if (s <= -1) return -0.5;
  if (s >= 1) return 0.5;
  return 0.5 * (s + std::sin(pi * s) / pi);
}
}  // namespace

VoidFraction::VoidFraction(const flow::StaggeredGrid& grid, double half_width,
                           double minimum_voidage)
    : grid_(grid), half_width_(half_width), minimum_voidage_(minimum_voidage) {
  double widest = 0, narrowest = 1e300;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < grid.cells(d); ++i) {
      widest = std::max(widest, grid.axis(d).width(i));
      narrowest = std::min(narrowest, grid.axis(d).width(i));
    }
  if (!(half_width >= widest * (1 - 1e-9)))
    throw InputError(fmt::format(
        "void fraction: the kernel's half-width {:.4g} m is narrower than the widest cell ({:.4g} "
        "m); it must be wider than a cell",
        half_width, widest));
  if (half_width > 2 * narrowest * (1 + 1e-9))
    throw InputError(fmt::format(
        "void fraction: the kernel's half-width {:.4g} m reaches beyond two of the narrowest cells "
        "({:.4g} m), the ghost layers a rank holds; use a more uniform grid or a narrower kernel",
        half_width, narrowest));
  if (!(minimum_voidage > 0 && minimum_voidage < 1))
    throw InputError("void fraction: the minimum voidage must lie in (0, 1)");
  PETSC_CHECK(DMCreateLocalVector(grid.dm(), &local_));
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), &solid_));
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), &voidage_));
  clear();
}

VoidFraction::~VoidFraction() {
  if (volume_) DMDAVecRestoreArray(grid_.dm(), local_, &volume_);
  VecDestroy(&local_);
  VecDestroy(&solid_);
  VecDestroy(&voidage_);
}

void VoidFraction::clear() {
  if (volume_) PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), local_, &volume_));
  PETSC_CHECK(VecSet(local_, 0.0));
  PETSC_CHECK(DMDAVecGetArray(grid_.dm(), local_, &volume_));
}

// The exact integral of k((x' - x)/b)/b over each cell the kernel touches, the part beyond a wall
// mirrored onto the cells it faces.
VoidFraction::Weights VoidFraction::weights(int d, double x) const {
  const flow::Axis& axis = grid_.axis(d);
  const int n = axis.cells();
  const double b = half_width_;
  // The cells containing x - b and x + b, by bisection over the faces (periodic: unwrapped).
  const auto& f = axis.faces();
  auto inside = [&](double y) {
    return std::clamp(int(std::upper_bound(f.begin(), f.end(), y) - f.begin()) - 1, 0, n - 1);
  };
  auto cell_of = [&](double y) {
    if (grid_.periodic(d)) {
      const int wraps = int(std::floor((y - axis.lower()) / axis.length()));
      return inside(y - wraps * axis.length()) + wraps * n;
    }
    // Beyond a wall: the mirror image of the cell that holds the mirrored point.
    if (y < axis.lower()) return -1 - inside(2 * axis.lower() - y);
    if (y > axis.upper()) return 2 * n - 1 - inside(2 * axis.upper() - y);
    return inside(y);
  };
  auto face = [&](int i) {  // face i, unwrapped across periodic sides, mirrored beyond walls
    if (grid_.periodic(d)) {
      const int wraps = int(std::floor(double(i) / n));
      return axis.face(i - wraps * n) + wraps * axis.length();
    }
    if (i < 0) return 2 * axis.lower() - axis.face(-i);
    if (i > n) return 2 * axis.upper() - axis.face(2 * n - i);
    return axis.face(i);
  };
  // Each cell's share, beyond a wall added to the cell it mirrors.
  std::array<int, 16> target{};
  std::array<double, 16> share{};
  int entries = 0;
  // A sliver of 1e-9 b at either end carries a weight of order 1e-27 (k vanishes there to second
  // order, its integral to third) and is left out, so that b = two cells never reaches a third
  // through rounding.
  const double reach = b * (1 - 1e-9);
  const int first = cell_of(x - reach), last = cell_of(x + reach);
  for (int i = first; i <= last; ++i) {
    int t = i;
    if (!grid_.periodic(d)) {
      if (i < 0) t = -1 - i;
      if (i >= n) t = 2 * n - 1 - i;
    }
    const double w = cumulative((face(i + 1) - x) / b) - cumulative((face(i) - x) / b);
    int k = 0;
    while (k < entries && target[std::size_t(k)] != t) ++k;
    if (k == entries) {
      if (entries == int(target.size())) throw Error("void fraction: a kernel over too many cells");
      target[std::size_t(entries)] = t;
      share[std::size_t(entries++)] = 0;
    }
    share[std::size_t(k)] += w;
  }
  Weights out;
  out.first = *std::min_element(target.begin(), target.begin() + entries);
  for (int k = 0; k < entries; ++k) {
    const int slot = target[std::size_t(k)] - out.first;
    if (slot >= int(out.w.size())) throw Error("void fraction: a kernel over too many cells");
    out.w[std::size_t(slot)] += share[std::size_t(k)];
    out.count = std::max(out.count, slot + 1);
  }
  return out;
}

std::array<VoidFraction::Weights, 3> VoidFraction::sphere_weights(const Vec3& x) const {
  std::array<Weights, 3> w;
  for (int d = 0; d < 3; ++d) w[std::size_t(d)] = weights(d, x(d));
  const flow::IndexRange& g = grid_.ghosted();
  for (int c = 0; c < 3; ++c) {
    const Weights& wc = w[std::size_t(c)];
    const int lo = wc.first, hi = wc.first + wc.count;
    // Periodic indices come wrapped into the ghosted range by the DMDA; others must lie in it.
    if (lo < g.begin[c] || hi > g.end[c])
      throw Error(fmt::format(
          "void fraction: a particle at ({:.4g}, {:.4g}, {:.4g}) reaches cells {} to {} along {}, "
          "outside this rank's ghost layers ({} to {}): is it in this rank's cells?",
          x.x(), x.y(), x.z(), lo, hi - 1, "xyz"[c], g.begin[c], g.end[c] - 1));
  }
  return w;
}

void VoidFraction::add_sphere(const Vec3& x, double volume) {
  const std::array<Weights, 3> w = sphere_weights(x);
  for (int k = 0; k < w[2].count; ++k)
    for (int j = 0; j < w[1].count; ++j)
      for (int i = 0; i < w[0].count; ++i)
        volume_[w[2].first + k][w[1].first + j][w[0].first + i] +=
            volume * w[0].w[std::size_t(i)] * w[1].w[std::size_t(j)] * w[2].w[std::size_t(k)];
}

namespace {
// Calls visit(centre, part, whole) for each sphere of a particle of `type` at x, orientation q:
// its share of the particle's volume is part / whole (the spheres' own volumes, as r^3 over the
// sum of r^3); a sphere is one of share 1 / 1. The spread and its transpose both go through here,
// so their weights are the same.
template <class Visit>
void for_each_sphere(const dem::ParticleType& type, const Vec3& x, const Quat& q, Visit visit) {
  if (type.is_sphere) return visit(x, 1.0, 1.0);
  double spheres = 0;
  for (const auto& s : type.spheres) spheres += s.radius * s.radius * s.radius;
  for (const auto& s : type.spheres)
    visit(x + q * s.centre, s.radius * s.radius * s.radius, spheres);
}
}  // namespace

void VoidFraction::add_particle(const dem::ParticleType& type, const Vec3& x, const Quat& q) {
  const double volume = type.mass / type.density;
  for_each_sphere(type, x, q, [&](const Vec3& centre, double part, double whole) {
    add_sphere(centre, volume * part / whole);
  });
}

void VoidFraction::add_sphere_means(const Vec3& x, double scale,
                                    const flow::LocalField* const* fields, int count,
                                    double* means) const {
  const std::array<Weights, 3> w = sphere_weights(x);
  for (int k = 0; k < w[2].count; ++k)
    for (int j = 0; j < w[1].count; ++j)
      for (int i = 0; i < w[0].count; ++i) {
        const double weight =
            scale * w[0].w[std::size_t(i)] * w[1].w[std::size_t(j)] * w[2].w[std::size_t(k)];
        for (int f = 0; f < count; ++f)
          means[f] += weight * (*fields[f])(w[0].first + i, w[1].first + j, w[2].first + k);
      }
}

template <int N>
std::array<double, N> VoidFraction::particle_means(
    const dem::ParticleType& type, const Vec3& x, const Quat& q,
    const std::array<const flow::LocalField*, N>& fields) const {
  std::array<double, N> means{};
  for_each_sphere(type, x, q, [&](const Vec3& centre, double part, double whole) {
    add_sphere_means(centre, part / whole, fields.data(), N, means.data());
  });
  return means;
}

double VoidFraction::kernel_mean(const dem::ParticleType& type, const Vec3& x, const Quat& q,
                                 const flow::LocalField& field) const {
  return particle_means<1>(type, x, q, {&field})[0];
}

Vec3 VoidFraction::kernel_mean(const dem::ParticleType& type, const Vec3& x, const Quat& q,
                               const std::array<const flow::LocalField*, 3>& fields) const {
  const std::array<double, 3> m = particle_means<3>(type, x, q, fields);
  return {m[0], m[1], m[2]};
}

void VoidFraction::assemble() {
  PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), local_, &volume_));
  volume_ = nullptr;
  PETSC_CHECK(VecSet(solid_, 0.0));
  PETSC_CHECK(DMLocalToGlobalBegin(grid_.dm(), local_, ADD_VALUES, solid_));
  PETSC_CHECK(DMLocalToGlobalEnd(grid_.dm(), local_, ADD_VALUES, solid_));
  PetscScalar ***solid, ***voidage;
  PETSC_CHECK(DMDAVecGetArray(grid_.dm(), solid_, &solid));
  PETSC_CHECK(DMDAVecGetArray(grid_.dm(), voidage_, &voidage));
  const flow::IndexRange& o = grid_.owned();
  long clamped = 0;
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i) {
        const double cell =
            grid_.axis(0).width(i) * grid_.axis(1).width(j) * grid_.axis(2).width(k);
        double fraction = solid[k][j][i] / cell;
        if (fraction > 1 - minimum_voidage_) {
          fraction = 1 - minimum_voidage_;
          ++clamped;
        }
        solid[k][j][i] = fraction;
        voidage[k][j][i] = 1 - fraction;
      }
  PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), voidage_, &voidage));
  PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), solid_, &solid));
  MPI_Allreduce(&clamped, &clamped_, 1, MPI_LONG, MPI_SUM, grid_.comm());
  PETSC_CHECK(VecSet(local_, 0.0));
  PETSC_CHECK(DMDAVecGetArray(grid_.dm(), local_, &volume_));
}

double VoidFraction::total_solid_volume() const {
  const PetscScalar*** solid;
  PETSC_CHECK(DMDAVecGetArrayRead(grid_.dm(), solid_, &solid));
  const flow::IndexRange& o = grid_.owned();
  double total = 0;
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i)
        total += solid[k][j][i] * grid_.axis(0).width(i) * grid_.axis(1).width(j) *
                 grid_.axis(2).width(k);
  PETSC_CHECK(DMDAVecRestoreArrayRead(grid_.dm(), solid_, &solid));
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, grid_.comm());
  return total;
}

}  // namespace shapeflow::coupling

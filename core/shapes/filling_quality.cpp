#include "core/shapes/filling_quality.hpp"

#include <cmath>
#include <limits>

namespace shapeflow {

namespace {

// Quasi-uniform points on a unit sphere (Fibonacci lattice).
std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> points;
  const double golden = pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
    points.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return points;
}

// Points of the union's boundary: points of each sphere that no other sphere covers.
std::vector<Vec3> union_surface(const std::vector<SubSphere>& spheres, double spacing) {
  std::vector<Vec3> surface;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const double r = spheres[i].radius;
    const int n = std::max(32, int(4 * pi * r * r / (spacing * spacing)));
    for (const Vec3& u : fibonacci_sphere(n)) {
      const Vec3 x = spheres[i].centre + r * u;
      bool exposed = true;
      for (std::size_t j = 0; j < spheres.size() && exposed; ++j)
        if (j != i && (x - spheres[j].centre).norm() < spheres[j].radius) exposed = false;
      if (exposed) surface.push_back(x);
    }
  }
  return surface;
}

// Distance from a point inside the union to its boundary. The nearest boundary point lies on one
// sphere: at the radial projection of x if no other sphere covers it, else on the exposed part of
// that sphere, which the envelope samples represent.
double depth_in_union(const std::vector<SubSphere>& spheres, const std::vector<Vec3>& envelope,
                      const Vec3& x) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Vec3 offset = x - spheres[i].centre;
    if (offset.norm() >= spheres[i].radius || offset.norm() == 0) continue;
    const Vec3 q = spheres[i].centre + spheres[i].radius * offset.normalized();
    bool exposed = true;
    for (std::size_t j = 0; j < spheres.size() && exposed; ++j)
      if (j != i && (q - spheres[j].centre).norm() < spheres[j].radius) exposed = false;
    if (exposed) d = std::min(d, spheres[i].radius - offset.norm());
  }
  for (const Vec3& y : envelope) d = std::min(d, (x - y).norm());
  return d;
}

}  // namespace

FillingQuality assess_filling(const Shape& shape, const std::vector<SubSphere>& spheres,
                              int cells) {
  const MassProperties body = shape.mass_properties();
  FillingQuality q;
  q.spheres = int(spheres.size());

  // Volume, symmetric difference and inertia of the union by midpoint sampling.
  Vec3 lo = -shape.half_extent(), hi = shape.half_extent();
  for (const auto& s : spheres) {
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
  }
  const double h = (hi - lo).maxCoeff() / cells, cell_volume = h * h * h;
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>();
  double union_volume = 0, body_volume = 0, mismatch = 0;
  Mat3 union_inertia = Mat3::Zero();
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Vec3 x = lo + h * Vec3(i + 0.5, j + 0.5, k + 0.5);
        bool in_union = false;
        for (const auto& s : spheres)
          if ((x - s.centre).squaredNorm() < s.radius * s.radius) {
            in_union = true;
            break;
          }
        const bool in_body = shape.contains(x);
        if (in_body) body_volume += cell_volume;
        if (in_union != in_body) mismatch += cell_volume;
        if (!in_union) continue;
        union_volume += cell_volume;
        union_inertia += cell_volume * (x.squaredNorm() * Mat3::Identity() - x * x.transpose());
      }
  q.volume_error = (union_volume - body.volume) / body.volume;
  q.sampling_error = (body_volume - body.volume) / body.volume;
  q.symmetric_difference = mismatch / body.volume;
  for (int a = 0; a < 3; ++a) {
    const double exact = body.inertia_per_density(a, a);
    q.inertia_error = std::max(q.inertia_error, std::abs(union_inertia(a, a) - exact) / exact);
  }

  // Two-sided distances between the surfaces.
  const double spacing = body.d_eq() / 64.0;
  const SurfaceMarkers body_surface = shape.surface_markers(spacing);
  const std::vector<Vec3> envelope = union_surface(spheres, spacing);
  double sum = 0;
  std::size_t count = 0;
  auto record = [&](double d) {
    q.max_distance = std::max(q.max_distance, d);
    sum += d * d;
    ++count;
  };
  for (const Vec3& x : envelope) record(std::abs(shape.signed_distance(x)));
  for (const Vec3& x : body_surface.position) {
    double d = union_signed_distance(spheres, x);
    if (d < 0) d = depth_in_union(spheres, envelope, x);
    record(d);
  }
  q.rms_distance = std::sqrt(sum / std::max<std::size_t>(count, 1));
  return q;
}

}  // namespace shapeflow

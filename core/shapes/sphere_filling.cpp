#include "core/shapes/sphere_filling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace shapeflow {

double union_signed_distance(const std::vector<SubSphere>& spheres, const Vec3& x) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& s : spheres) d = std::min(d, (x - s.centre).norm() - s.radius);
  return d;
}

namespace {

struct Sample {
  Vec3 x;
  double target;  // the body's signed distance at x
  double weight;
};

struct InteriorPoint {
  Vec3 x;
  double depth;  // distance to the surface
};

std::vector<Sample> band_samples(const Shape& shape, double spacing, double band) {
  const SurfaceMarkers markers = shape.surface_markers(spacing);
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < markers.size(); ++i)
    for (double offset : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      const Vec3 x = markers.position[i] + offset * band * markers.normal[i];
      samples.push_back({x, shape.signed_distance(x), markers.area[i]});
    }
  return samples;
}

std::vector<InteriorPoint> interior_points(const Shape& shape, double d_eq) {
  const Vec3 half = shape.half_extent();
  const double g = std::min(d_eq / 24.0, half.minCoeff() / 6.0);
  std::vector<InteriorPoint> points;
  for (double x = -half.x() + 0.5 * g; x < half.x(); x += g)
    for (double y = -half.y() + 0.5 * g; y < half.y(); y += g)
      for (double z = -half.z() + 0.5 * g; z < half.z(); z += g) {
        const Vec3 p(x, y, z);
        if (!shape.contains(p)) continue;
        points.push_back({p, -shape.signed_distance(p)});
      }
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.depth > b.depth; });
  return points;
}

bool covered(const std::vector<SubSphere>& spheres, const Vec3& x) {
  for (const auto& s : spheres)
    if ((x - s.centre).squaredNorm() < s.radius * s.radius) return true;
  return false;
}

// The deepest interior point that no sphere covers, as a new inscribed sphere.
bool add_inscribed_sphere(std::vector<SubSphere>& spheres, const std::vector<InteriorPoint>& pts) {
  for (const auto& p : pts)
    if (!covered(spheres, p.x)) {
      spheres.push_back({p.x, p.depth});
      return true;
    }
  return false;
}

struct Fit {
  std::vector<SubSphere>& spheres;
  const std::vector<Sample>& samples;

  int active(const Vec3& x, double& distance) const {
    int best = 0;
    distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < int(spheres.size()); ++i) {
      const double d = (x - spheres[i].centre).norm() - spheres[i].radius;
      if (d < distance) {
        distance = d;
        best = i;
      }
    }
    return best;
  }

  double cost() const {
    double sum = 0, d = 0;
    for (const auto& s : samples) {
      active(s.x, d);
      sum += s.weight * (d - s.target) * (d - s.target);
    }
    return sum;
  }

  // Levenberg-Marquardt on the block-diagonal normal equations; returns the spheres that no
  // sample selects.
  std::vector<int> run(int max_iterations) {
    const int n = int(spheres.size());
    double lambda = 1e-3, current = cost();
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      std::vector<Eigen::Matrix4d> normal(n, Eigen::Matrix4d::Zero());
      std::vector<Eigen::Vector4d> gradient(n, Eigen::Vector4d::Zero());
      double d = 0;
      for (const auto& s : samples) {
        const int i = active(s.x, d);
        const Vec3 offset = s.x - spheres[i].centre;
        const double length = std::max(offset.norm(), 1e-300);
        Eigen::Vector4d jacobian;
        jacobian << -offset / length, -1.0;  // d(|x - c| - r)/d(c, r)
        normal[i] += s.weight * jacobian * jacobian.transpose();
        gradient[i] += s.weight * (d - s.target) * jacobian;
      }
      const std::vector<SubSphere> before = spheres;
      bool improved = false;
      for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
        for (int i = 0; i < n; ++i) {
          Eigen::Matrix4d a = normal[i];
          a.diagonal() += lambda * normal[i].diagonal() + Eigen::Vector4d::Constant(1e-14);
          const Eigen::Vector4d step = a.ldlt().solve(-gradient[i]);
          spheres[i].centre = before[i].centre + step.head<3>();
          spheres[i].radius = std::max(before[i].radius + step(3), 1e-3 * before[i].radius);
        }
        const double trial = cost();
        if (trial < current) {
          improved = true;
          const double gain = (current - trial) / current;
          current = trial;
          lambda = std::max(lambda / 3.0, 1e-9);
          if (gain < 1e-9) iteration = max_iterations;
        } else {
          lambda *= 4.0;
        }
      }
      if (!improved) {
        spheres = before;
        break;
      }
    }
    std::vector<int> used(n, 0), unused;
    double d = 0;
    for (const auto& s : samples) used[active(s.x, d)] = 1;
    for (int i = 0; i < n; ++i)
      if (!used[i]) unused.push_back(i);
    return unused;
  }
};

}  // namespace

std::vector<SubSphere> fill_with_spheres(const Shape& shape, int count,
                                         const FillingOptions& options) {
  if (count < 1) throw Error("a filling needs at least one sphere");
  const double d_eq = shape.mass_properties().d_eq();
  const double spacing = options.sample_spacing > 0 ? options.sample_spacing : d_eq / 24.0;
  const auto interior = interior_points(shape, d_eq);
  if (interior.empty()) throw Error("the shape has no interior sample points");

  // One sphere: the volume-equivalent sphere at the centre of mass is the natural choice.
  if (count == 1) return {{Vec3::Zero(), 0.5 * d_eq}};

  std::vector<SubSphere> spheres;
  while (int(spheres.size()) < count)
    if (!add_inscribed_sphere(spheres, interior)) {
      // Every sample is covered: split the largest sphere's place with a smaller copy.
      const auto largest = std::max_element(spheres.begin(), spheres.end(),
                                            [](auto& a, auto& b) { return a.radius < b.radius; });
      spheres.push_back({largest->centre, 0.5 * largest->radius});
    }

  const double band = std::min(0.08 * d_eq, 0.5 * shape.half_extent().minCoeff());
  const auto samples = band_samples(shape, spacing, band);
  Fit fit{spheres, samples};
  for (int round = 0; round <= options.reseed_rounds; ++round) {
    const auto unused = fit.run(options.max_iterations);
    if (unused.empty() || round == options.reseed_rounds) break;
    // Re-seed swallowed spheres where the body is least covered.
    std::vector<SubSphere> kept;
    for (int i = 0; i < int(spheres.size()); ++i)
      if (std::find(unused.begin(), unused.end(), i) == unused.end()) kept.push_back(spheres[i]);
    spheres = kept;
    for (std::size_t k = 0; k < unused.size(); ++k)
      if (!add_inscribed_sphere(spheres, interior)) {
        spheres.push_back({spheres.front().centre, 0.5 * spheres.front().radius});
      }
  }
  return spheres;
}

}  // namespace shapeflow

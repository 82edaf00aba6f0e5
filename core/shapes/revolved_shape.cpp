#include "core/shapes/revolved_shape.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/gauss_legendre.hpp"

namespace shapeflow {

MeridianSegment elliptic_arc(double a, double c, double z_centre, double theta0, double theta1) {
  const double span = theta1 - theta0;
  return {[=](double t) {
            const double q = theta0 + span * t;
            return Vec2(a * std::sin(q), z_centre + c * std::cos(q));
          },
          [=](double t) {
            const double q = theta0 + span * t;
            return Vec2(span * a * std::cos(q), -span * c * std::sin(q));
          }};
}

MeridianSegment straight_segment(const Vec2& from, const Vec2& to) {
  return {[=](double t) { return Vec2(from + t * (to - from)); },
          [=](double) { return Vec2(to - from); }};
}

namespace {

double speed(const MeridianSegment& s, double t) {
  return s.derivative(t).norm();
}

double arc_length(const MeridianSegment& s, double t0, double t1) {
  return integrate([&](double t) { return speed(s, t); }, t0, t1);
}

// The parameter at which the arc length from t = 0 reaches `target` (Newton, bisection-guarded).
double parameter_at_arc_length(const MeridianSegment& s, double target, double total) {
  double lo = 0, hi = 1, t = target / total;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double error = arc_length(s, 0, t) - target;
    if (std::abs(error) < 1e-15 * total) break;
    if (error > 0)
      hi = t;
    else
      lo = t;
    double next = t - error / speed(s, t);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
  }
  return t;
}

// Outward normal in the meridian plane, (r, z) components: the tangent turned by -90 degrees
// (the meridian runs from the top pole down, the body lies to its left).
Vec2 outward_normal(const MeridianSegment& s, double t) {
  const Vec2 d = s.derivative(t).normalized();
  return {-d.y(), d.x()};
}

struct MeridianPoint {
  int segment;
  double t;
};

double band_area(const std::vector<MeridianSegment>& segments, MeridianPoint from,
                 MeridianPoint to) {
  double area = 0;
  for (int s = from.segment; s <= to.segment; ++s) {
    const double t0 = s == from.segment ? from.t : 0.0, t1 = s == to.segment ? to.t : 1.0;
    if (t1 <= t0) continue;
    const auto& seg = segments[s];
    area += integrate([&](double t) { return 2 * pi * seg.point(t).x() * speed(seg, t); }, t0, t1,
                      2, 16);
  }
  return area;
}

}  // namespace

SurfaceMarkers RevolvedShape::surface_markers(double h) const {
  if (!(h > 0)) throw Error("marker spacing must be positive");
  const auto segments = meridian();

  // Nodes along the meridian: each segment split into round(L / h) equal arc-length intervals.
  struct Node {
    MeridianPoint where;
    double arc;  // global arc length
  };
  std::vector<Node> nodes;
  std::vector<MeridianPoint> band_edges;  // between consecutive nodes
  double arc_offset = 0;
  for (int s = 0; s < int(segments.size()); ++s) {
    const double length = arc_length(segments[s], 0, 1);
    const int intervals = std::max(1, int(std::lround(length / h)));
    for (int k = (s == 0 ? 0 : 1); k <= intervals; ++k) {
      const double target = length * k / intervals;
      nodes.push_back(
          {{s, parameter_at_arc_length(segments[s], target, length)}, arc_offset + target});
      if (k > 0) {
        const double middle = length * (k - 0.5) / intervals;
        band_edges.push_back({s, parameter_at_arc_length(segments[s], middle, length)});
      }
    }
    arc_offset += length;
  }

  SurfaceMarkers markers;
  const double pole_tolerance = 1e-9 * arc_offset;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const MeridianPoint from = j == 0 ? MeridianPoint{0, 0.0} : band_edges[j - 1];
    const MeridianPoint to =
        j + 1 == nodes.size() ? MeridianPoint{int(segments.size()) - 1, 1.0} : band_edges[j];
    const double area = band_area(segments, from, to);
    const auto& [s, t] = nodes[j].where;
    const Vec2 rz = segments[s].point(t);
    // At a segment end shared by two segments (a rim), the normal bisects the two.
    Vec2 normal = outward_normal(segments[s], t);
    if (t == 1.0 && s + 1 < int(segments.size()))
      normal = (normal + outward_normal(segments[s + 1], 0.0)).normalized();
    if (rz.x() < pole_tolerance) {
      markers.position.push_back({0, 0, rz.y()});
      markers.normal.push_back({0, 0, rz.y() > 0 ? 1.0 : -1.0});
      markers.area.push_back(area);
      continue;
    }
    const double before = j > 0 ? nodes[j].arc - nodes[j - 1].arc : 0;
    const double after = j + 1 < nodes.size() ? nodes[j + 1].arc - nodes[j].arc : 0;
    const double local_h = (before > 0 && after > 0) ? 0.5 * (before + after) : before + after;
    const int count = std::max(3, int(std::lround(2 * pi * rz.x() / local_h)));
    const double stagger = (j % 2) * 0.5;
    for (int k = 0; k < count; ++k) {
      const double angle = 2 * pi * (k + stagger) / count;
      const double c = std::cos(angle), sn = std::sin(angle);
      markers.position.push_back({rz.x() * c, rz.x() * sn, rz.y()});
      markers.normal.push_back({normal.x() * c, normal.x() * sn, normal.y()});
      markers.area.push_back(area / count);
    }
  }
  return markers;
}

MassProperties RevolvedShape::quadrature_mass_properties() const {
  MassProperties m;
  double volume = 0, area = 0, z_moment = 0, izz = 0, ixx = 0;
  for (const auto& seg : meridian()) {
    auto along = [&](auto integrand) {
      return integrate([&](double t) { return integrand(seg.point(t), seg.derivative(t)); }, 0, 1,
                       32, 20);
    };
    // Slices of thickness -dz: volume pi r^2, moments of a disc (r^2/2 axial, r^2/4 + z^2
    // transverse).
    volume += along([](Vec2 p, Vec2 d) { return -pi * p.x() * p.x() * d.y(); });
    area += along([](Vec2 p, Vec2 d) { return 2 * pi * p.x() * d.norm(); });
    z_moment += along([](Vec2 p, Vec2 d) { return -pi * p.x() * p.x() * p.y() * d.y(); });
    izz += along([](Vec2 p, Vec2 d) { return -0.5 * pi * std::pow(p.x(), 4) * d.y(); });
    ixx += along([](Vec2 p, Vec2 d) {
      const double r2 = p.x() * p.x();
      return -pi * r2 * (0.25 * r2 + p.y() * p.y()) * d.y();
    });
  }
  m.volume = volume;
  m.area = area;
  const double z_centre = z_moment / volume;
  m.centre_of_mass = Vec3(0, 0, z_centre);
  ixx -= volume * z_centre * z_centre;  // parallel axis theorem: about the centre of mass
  m.inertia_per_density = Vec3(ixx, ixx, izz).asDiagonal();
  return m;
}

}  // namespace shapeflow

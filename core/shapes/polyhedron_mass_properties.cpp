#include <array>

#include "core/shapes/mesh_shape.hpp"

namespace shapeflow {

namespace {
// Eberly's subexpressions for one coordinate of a triangle's vertices.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  const double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
  Sub s;
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}
}  // namespace

MassProperties polyhedron_mass_properties(const std::vector<Vec3>& v,
                                          const std::vector<std::array<int, 3>>& triangles) {
  // Integrals over the volume of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx, by the divergence theorem.
  std::array<double, 10> s{};
  double area = 0;
  for (const auto& t : triangles) {
    const Vec3 &p0 = v[t[0]], &p1 = v[t[1]], &p2 = v[t[2]];
    const Vec3 d = (p1 - p0).cross(p2 - p0);
    area += 0.5 * d.norm();
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    s[0] += d.x() * x.f1;
    s[1] += d.x() * x.f2;
    s[2] += d.y() * y.f2;
    s[3] += d.z() * z.f2;
    s[4] += d.x() * x.f3;
    s[5] += d.y() * y.f3;
    s[6] += d.z() * z.f3;
    s[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    s[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    s[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  constexpr std::array<double, 10> scale{1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                                         1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) s[i] *= scale[i];

  MassProperties m;
  m.volume = s[0];
  m.area = area;
  const Vec3 c = Vec3(s[1], s[2], s[3]) / s[0];
  m.centre_of_mass = c;
  Mat3 inertia;
  inertia(0, 0) = s[5] + s[6] - m.volume * (c.y() * c.y() + c.z() * c.z());
  inertia(1, 1) = s[4] + s[6] - m.volume * (c.z() * c.z() + c.x() * c.x());
  inertia(2, 2) = s[4] + s[5] - m.volume * (c.x() * c.x() + c.y() * c.y());
  inertia(0, 1) = inertia(1, 0) = -(s[7] - m.volume * c.x() * c.y());
  inertia(1, 2) = inertia(2, 1) = -(s[8] - m.volume * c.y() * c.z());
  inertia(0, 2) = inertia(2, 0) = -(s[9] - m.volume * c.z() * c.x());
  m.inertia_per_density = inertia;
  return m;
}

}  // namespace shapeflow

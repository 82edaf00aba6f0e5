// Divergence-theorem mass properties of triangulated surfaces (Eberly 2002).
#include <gtest/gtest.h>

#include "core/shapes/mesh_shape.hpp"
#include "core/shapes/primitives.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

TEST(PolyhedronMassProperties, UnitCubeIsExact) {
  const auto cube = test::unit_cube_mesh();
  const MassProperties m = polyhedron_mass_properties(cube.vertices, cube.triangles);
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
  EXPECT_NEAR(m.area, 6.0, 1e-15);
  EXPECT_NEAR((m.centre_of_mass - Vec3::Constant(0.5)).norm(), 0.0, 1e-15);
  // A cube of side 1 about its centre: I = m/6 on the diagonal, no products of inertia.
  EXPECT_NEAR((m.inertia_per_density - Mat3::Identity() / 6.0).norm(), 0.0, 1e-15);
}

TEST(PolyhedronMassProperties, TranslatedAndRotatedCube) {
  auto cube = test::unit_cube_mesh();
  const Mat3 rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& v : cube.vertices) v = rotation * (2.0 * v) + Vec3(5, -3, 1);
  const MassProperties m = polyhedron_mass_properties(cube.vertices, cube.triangles);
  EXPECT_NEAR(m.volume, 8.0, 1e-12);
  EXPECT_NEAR((m.centre_of_mass - (rotation * Vec3::Constant(1.0) + Vec3(5, -3, 1))).norm(), 0,
              1e-12);
  // Side 2: I = m s^2 / 6 = 8 * 4 / 6, invariant under rotation because it is isotropic.
  EXPECT_NEAR((m.inertia_per_density - Mat3::Identity() * 32.0 / 6.0).norm(), 0.0, 1e-11);
}

// Inscribed triangulations converge at second order in the edge length (the chord error of a
// smooth surface).
TEST(PolyhedronMassProperties, SecondOrderConvergenceOnSpheresAndSpheroids) {
  for (const auto& [a, c] : {std::pair{1.0, 1.0}, std::pair{1.0, 2.5}}) {
    const MassProperties exact = Spheroid(a, c).mass_properties();
    std::vector<double> h, ev, ea, ei;
    for (int level = 3; level <= 5; ++level) {
      const auto mesh = test::spheroid_mesh(a, c, level);
      const MassProperties m = polyhedron_mass_properties(mesh.vertices, mesh.triangles);
      h.push_back(mesh.mean_edge_length());
      ev.push_back(std::abs(m.volume - exact.volume) / exact.volume);
      ea.push_back(std::abs(m.area - exact.area) / exact.area);
      ei.push_back(std::abs(m.inertia_per_density(2, 2) - exact.inertia_per_density(2, 2)) /
                   exact.inertia_per_density(2, 2));
    }
    for (const auto* e : {&ev, &ea, &ei})
      for (int k = 0; k + 1 < 3; ++k) {
        const double order = std::log((*e)[k] / (*e)[k + 1]) / std::log(h[k] / h[k + 1]);
        EXPECT_NEAR(order, 2.0, 0.15) << "a = " << a << ", c = " << c << ", level " << k + 3;
      }
  }
}

}  // namespace
}  // namespace shapeflow

// Meshes read through CGAL: body frame, checks on the surface, markers.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/geometry/nearest_neighbour.hpp"
#include "core/shapes/mesh_shape.hpp"
#include "core/shapes/primitives.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

TEST(MeshShape, MovesARotatedSpheroidIntoItsBodyFrame) {
  const auto dir = test::fresh_temp_dir("mesh-frame");
  auto mesh = test::spheroid_mesh(1.0, 2.5, 5);
  const Mat3 rotation = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.5).normalized()).toRotationMatrix();
  for (auto& v : mesh.vertices) v = rotation * v + Vec3(10, 20, -5);
  test::write_mesh(dir / "spheroid.off", mesh);
  const MeshShape shape(dir / "spheroid.off", 1e-3, 0.0, "test");
  const MassProperties m = shape.mass_properties();
  EXPECT_NEAR(m.centre_of_mass.norm(), 0.0, 1e-15);
  // Principal axes: symmetry axis on z; off-diagonal terms vanish.
  EXPECT_NEAR(shape.half_extent().z(), 2.5e-3, 2e-5);
  EXPECT_NEAR(shape.half_extent().x(), 1e-3, 2e-5);  // the polygon's vertices lie on the surface
  // The file's body sat 2e4 d_eq from the origin: moving it home costs about 4 of the 16 digits,
  // so the products of inertia vanish to 1e-10 of the moments, not to 1e-16.
  EXPECT_NEAR(m.inertia_per_density(0, 1), 0.0, 1e-10 * m.inertia_per_density(0, 0));
  EXPECT_NEAR(m.inertia_per_density(0, 2), 0.0, 1e-10 * m.inertia_per_density(0, 0));
  EXPECT_LT(m.inertia_per_density(2, 2), m.inertia_per_density(0, 0));
  // Mesh volume close to the exact spheroid (level 5: h ~ 0.05 a, error ~ 1e-3).
  const double exact = Spheroid(1e-3, 2.5e-3).mass_properties().volume;
  EXPECT_NEAR(m.volume, exact, 3e-3 * exact);
  // Signed distance: inside at the centre by about a, outside beyond the tip.
  EXPECT_NEAR(shape.signed_distance(Vec3::Zero()), -1e-3, 2e-5);
  EXPECT_NEAR(shape.signed_distance(Vec3(0, 0, 3.5e-3)), 1e-3, 2e-5);
}

TEST(MeshShape, RescalesToARequestedVolumeEquivalentDiameter) {
  const auto dir = test::fresh_temp_dir("mesh-scale");
  test::write_mesh(dir / "cube.stl", test::unit_cube_mesh());
  const MeshShape shape(dir / "cube.stl", 1.0, 2e-3, "test");
  EXPECT_NEAR(shape.mass_properties().d_eq(), 2e-3, 1e-15);
  EXPECT_EQ(shape.triangle_count(), 12u);
}

TEST(MeshShape, MarkersCoverTheAreaAtTheRequestedSpacing) {
  const auto dir = test::fresh_temp_dir("mesh-markers");
  test::write_mesh(dir / "spheroid.off", test::spheroid_mesh(1.0, 2.5, 5));
  const MeshShape shape(dir / "spheroid.off", 1.0, 0.0, "test");
  const double h = shape.mass_properties().d_eq() / 16;
  const auto markers = shape.surface_markers(h);
  double sum = 0;
  for (double a : markers.area) sum += a;
  EXPECT_NEAR(sum, shape.mass_properties().area, 1e-10 * sum);
  // Isotropic remeshing (Botsch & Kobbelt 2004) splits edges longer than 4/3 h; the nearest
  // neighbour of a vertex is its shortest edge.
  const auto nearest = nearest_neighbour_distances(markers.position, h);
  for (double d : nearest) {
    EXPECT_GT(d, 0.4 * h);
    EXPECT_LT(d, 4.0 / 3.0 * h);
  }
  // An equilateral triangulation of edge h has one vertex per (sqrt 3 / 2) h^2 of area.
  const double expected = shape.mass_properties().area / (std::sqrt(3.0) / 2 * h * h);
  EXPECT_NEAR(double(markers.size()), expected, 0.2 * expected);
}

TEST(MeshShape, RejectsMissingOpenAndUnreadableFiles) {
  const auto dir = test::fresh_temp_dir("mesh-bad");
  EXPECT_THROW(MeshShape(dir / "missing.stl", 1.0, 0.0, "case.toml:3: shape.file"), InputError);
  try {
    MeshShape(dir / "missing.stl", 1.0, 0.0, "case.toml:3: shape.file");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:3: shape.file: no such mesh file"),
              std::string::npos);
  }
  auto open = test::unit_cube_mesh();
  open.triangles.pop_back();
  test::write_mesh(dir / "open.stl", open);
  try {
    MeshShape(dir / "open.stl", 1.0, 0.0, "ctx");
    ADD_FAILURE() << "an open mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "garbage.off") << "this is not a mesh\n";
  EXPECT_THROW(MeshShape(dir / "garbage.off", 1.0, 0.0, "ctx"), InputError);
}

TEST(MeshShape, ReversesAnInwardOrientedSurface) {
  const auto dir = test::fresh_temp_dir("mesh-inward");
  auto cube = test::unit_cube_mesh();
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  test::write_mesh(dir / "inward.off", cube);
  const MeshShape shape(dir / "inward.off", 1.0, 0.0, "ctx");
  EXPECT_NEAR(shape.mass_properties().volume, 1.0, 1e-14);
}

}  // namespace
}  // namespace shapeflow

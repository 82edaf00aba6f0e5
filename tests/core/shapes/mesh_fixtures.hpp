#pragma once
// Test meshes made here, so that the mesh route is checked against closed forms.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::test {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  double mean_edge_length() const;
};

// An icosahedron subdivided `level` times, vertices projected onto the spheroid
// (x^2 + y^2)/a^2 + z^2/c^2 = 1; outward oriented.
TriangleMesh spheroid_mesh(double a, double c, int level);

TriangleMesh unit_cube_mesh();

// Writes OFF or ASCII STL (by the file's extension).
void write_mesh(const std::filesystem::path& path, const TriangleMesh& mesh);

// A fresh empty folder under the system's temporary folder.
std::filesystem::path fresh_temp_dir(const std::string& name);

}  // namespace shapeflow::test

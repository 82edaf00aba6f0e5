#include "tests/core/shapes/mesh_fixtures.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <map>

namespace shapeflow::test {

double TriangleMesh::mean_edge_length() const {
  double sum = 0;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) sum += (vertices[t[k]] - vertices[t[(k + 1) % 3]]).norm();
  return sum / (3.0 * triangles.size());
}

TriangleMesh spheroid_mesh(double a, double c, int level) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int i, int j) {
      const auto key = std::minmax(i, j);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      m.vertices.push_back((m.vertices[i] + m.vertices[j]).normalized());
      return midpoints[key] = int(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : m.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = finer;
  }
  for (auto& v : m.vertices) v = Vec3(a * v.x(), a * v.y(), c * v.z());
  return m;
}

TriangleMesh unit_cube_mesh() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // Two outward triangles per face.
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

void write_mesh(const std::filesystem::path& path, const TriangleMesh& m) {
  std::ofstream out(path);
  if (path.extension() == ".off") {
    out << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
    for (const auto& v : m.vertices)
      out << fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
    for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return;
  }
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]])
                       .cross(m.vertices[t[2]] - m.vertices[t[0]])
                       .normalized();
    out << fmt::format("facet normal {} {} {}\nouter loop\n", n.x(), n.y(), n.z());
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = m.vertices[t[k]];
      out << fmt::format("vertex {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid test\n";
}

std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("shapeflow-test-{}-{}", name, ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace shapeflow::test

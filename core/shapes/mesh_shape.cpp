#include "core/shapes/mesh_shape.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <optional>

#include "core/error.hpp"

namespace shapeflow {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

struct MeshShape::Impl {
  Mesh mesh;
  std::optional<Tree> tree;
  std::optional<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
  double area = 0;
};

namespace {

Vec3 to_vec(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

Mesh read_closed_mesh(const std::filesystem::path& file, const std::string& context) {
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("{}: no such mesh file: {}", context, file.string()));
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(file.string(), points, polygons) || polygons.empty())
    throw InputError(fmt::format("{}: cannot read a surface mesh from {} (STL, OFF, OBJ or PLY)",
                                 context, file.string()));
  PMP::repair_polygon_soup(points, polygons);
  if (!PMP::orient_polygon_soup(points, polygons))
    throw InputError(
        fmt::format("{}: the surface in {} is not orientable (a non-manifold edge "
                    "or a Moebius-like strip)",
                    context, file.string()));
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  PMP::triangulate_faces(mesh);
  std::size_t border_edges = 0;
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h)) ++border_edges;
  if (border_edges > 0)
    throw InputError(fmt::format("{}: the surface in {} is not closed: {} edges border a hole",
                                 context, file.string(), border_edges));
  if (PMP::does_self_intersect(mesh))
    throw InputError(
        fmt::format("{}: the surface in {} intersects itself", context, file.string()));
  if (!PMP::is_outward_oriented(mesh)) {
    spdlog::info("{}: the surface's normals point inwards; reversing them", file.string());
    PMP::reverse_face_orientations(mesh);
  }
  return mesh;
}

void mesh_arrays(const Mesh& mesh, std::vector<Vec3>& vertices,
                 std::vector<std::array<int, 3>>& triangles) {
  vertices.clear();
  triangles.clear();
  for (auto v : mesh.vertices()) vertices.push_back(to_vec(mesh.point(v)));
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = int(v.idx());
    triangles.push_back(t);
  }
}

// Principal axes as the columns of a proper rotation, the most distinct moment's axis last (z).
Mat3 principal_axes(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
  const Vec3 l = solver.eigenvalues();  // ascending
  const Mat3 e = solver.eigenvectors();
  Mat3 axes;
  if (l(1) - l(0) < l(2) - l(1))
    axes << e.col(0), e.col(1), e.col(2);
  else
    axes << e.col(1), e.col(2), e.col(0);
  if (axes.determinant() < 0) axes.col(0) *= -1;
  return axes;
}

}  // namespace

MeshShape::MeshShape(const std::filesystem::path& file, double scale, double d_eq,
                     const std::string& context)
    : impl_(std::make_unique<Impl>()) {
  Mesh& mesh = impl_->mesh;
  mesh = read_closed_mesh(file, context);

  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  mesh_arrays(mesh, vertices, triangles);
  for (auto& v : vertices) v *= scale;
  MassProperties file_frame = polyhedron_mass_properties(vertices, triangles);
  if (!(file_frame.volume > 0))
    throw InputError(
        fmt::format("{}: the surface in {} encloses no volume", context, file.string()));
  if (d_eq > 0) {
    const double extra = d_eq / file_frame.d_eq();
    scale *= extra;
    for (auto& v : vertices) v *= extra;
    file_frame = polyhedron_mass_properties(vertices, triangles);
  }
  translation_ = file_frame.centre_of_mass;
  rotation_ = principal_axes(file_frame.inertia_per_density);

  Vec3 extent = Vec3::Zero();
  for (auto vertex : mesh.vertices()) {
    const Vec3 body = rotation_.transpose() * (scale * to_vec(mesh.point(vertex)) - translation_);
    mesh.point(vertex) = Point(body.x(), body.y(), body.z());
    extent = extent.cwiseMax(body.cwiseAbs());
  }
  half_extent_ = extent;
  mesh_arrays(mesh, vertices, triangles);
  mass_ = polyhedron_mass_properties(vertices, triangles);
  impl_->area = mass_.area;
  impl_->tree.emplace(faces(mesh).first, faces(mesh).second, mesh);
  impl_->tree->accelerate_distance_queries();
  impl_->side.emplace(mesh);
}

MeshShape::~MeshShape() = default;

std::size_t MeshShape::triangle_count() const {
  return impl_->mesh.number_of_faces();
}

std::vector<std::pair<std::string, double>> MeshShape::dimensions() const {
  return {{"half_extent_x", half_extent_.x()},
          {"half_extent_y", half_extent_.y()},
          {"half_extent_z", half_extent_.z()}};
}

bool MeshShape::contains(const Vec3& x) const {
  return (*impl_->side)(Point(x.x(), x.y(), x.z())) == CGAL::ON_BOUNDED_SIDE;
}

double MeshShape::signed_distance(const Vec3& x) const {
  const double d = std::sqrt(impl_->tree->squared_distance(Point(x.x(), x.y(), x.z())));
  return contains(x) ? -d : d;
}

SurfaceMarkers MeshShape::surface_markers(double h) const {
  if (!(h > 0)) throw Error("marker spacing must be positive");
  // CGAL's remeshing settles at a mean edge below its target; two corrections of the target bring
  // the mean edge length to h within a few per cent.
  Mesh remeshed;
  double target = h;
  for (int pass = 0; pass < 3; ++pass) {
    remeshed = impl_->mesh;
    auto sharp = remeshed.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    PMP::detect_sharp_edges(remeshed, 60.0, sharp);
    PMP::isotropic_remeshing(faces(remeshed), target, remeshed,
                             CGAL::parameters::number_of_iterations(5)
                                 .edge_is_constrained_map(sharp)
                                 .protect_constraints(false));
    remeshed.collect_garbage();
    double length = 0;
    for (auto e : remeshed.edges())
      length += std::sqrt(CGAL::squared_distance(remeshed.point(remeshed.vertex(e, 0)),
                                                 remeshed.point(remeshed.vertex(e, 1))));
    length /= remeshed.number_of_edges();
    if (std::abs(length - h) < 0.03 * h) break;
    target *= h / length;
  }

  std::vector<double> vertex_area(remeshed.number_of_vertices(), 0.0);
  double total = 0;
  for (auto f : remeshed.faces()) {
    std::array<Vec3, 3> p;
    std::array<std::size_t, 3> id{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(remeshed.halfedge(f), remeshed)) {
      id[k] = v.idx();
      p[k++] = to_vec(remeshed.point(v));
    }
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    total += a;
    for (auto i : id) vertex_area[i] += a / 3.0;
  }
  SurfaceMarkers markers;
  const double correction = impl_->area / total;
  for (auto v : remeshed.vertices()) {
    markers.position.push_back(to_vec(remeshed.point(v)));
    markers.normal.push_back(to_vec(Point(CGAL::ORIGIN + PMP::compute_vertex_normal(v, remeshed))));
    markers.area.push_back(vertex_area[v.idx()] * correction);
  }
  return markers;
}

}  // namespace shapeflow

#pragma once
// Any closed, oriented triangulated surface read from STL, OFF, OBJ or PLY through CGAL. The mesh
// is moved into the body frame on reading: centre of mass to the origin, principal axes to x, y, z
// (the most distinct principal moment on z, so a body of revolution has its axis on z).
#include <filesystem>
#include <memory>

#include "core/shapes/shape.hpp"

namespace shapeflow {

// The divergence-theorem mass properties of a closed triangulated surface (Eberly, "Polyhedral Mass
// Properties (Revisited)", 2002): volume, centre of mass, inertia about the centre of mass, area.
MassProperties polyhedron_mass_properties(const std::vector<Vec3>& vertices,
                                          const std::vector<std::array<int, 3>>& triangles);

class MeshShape final : public Shape {
 public:
  // Throws InputError (with `context`, e.g. "case.toml:4: shape.file") if the file cannot be read,
  // is not closed, not orientable or self-intersecting. `scale` multiplies the coordinates; a
  // positive `d_eq` then rescales the body to that volume-equivalent diameter.
  MeshShape(const std::filesystem::path& file, double scale, double d_eq,
            const std::string& context);
  ~MeshShape() override;

  std::string kind() const override { return "mesh"; }
  std::vector<std::pair<std::string, double>> dimensions() const override;
  MassProperties mass_properties() const override { return mass_; }
  double signed_distance(const Vec3& x) const override;
  bool contains(const Vec3& x) const override;
  Vec3 half_extent() const override { return half_extent_; }
  // Vertices of an isotropic remeshing at edge length h (CGAL PMP, sharp edges kept), each
  // weighted by a third of its triangles' area, scaled so the weights sum to the mesh's area.
  SurfaceMarkers surface_markers(double spacing) const override;

  std::size_t triangle_count() const;
  // Where the file's frame went: x_body = rotation^T (scale x_file - translation).
  const Mat3& rotation() const { return rotation_; }
  const Vec3& translation() const { return translation_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  MassProperties mass_;
  Vec3 half_extent_ = Vec3::Zero();
  Mat3 rotation_ = Mat3::Identity();
  Vec3 translation_ = Vec3::Zero();
};

}  // namespace shapeflow

// `shapeflow shape CASE.toml -o DIR`: a shape's mass properties, IBM markers and multi-sphere
// filling, with their error figures; writes summary.json, markers.h5 and spheres.h5 (+ XDMF).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/geometry/nearest_neighbour.hpp"
#include "core/io/hdf5_file.hpp"
#include "core/io/summary_json.hpp"
#include "core/io/xdmf.hpp"
#include "core/runtime/runtime.hpp"
#include "core/shapes/filling_quality.hpp"
#include "core/shapes/revolved_shape.hpp"
#include "core/shapes/shape_factory.hpp"
#include "core/shapes/sphere_filling.hpp"
#include "core/version.hpp"

namespace shapeflow::cli {

namespace {

Schema shape_schema(const CaseFile& file) {
  Schema s;
  declare_shape_keys(s, file);
  s.real("material.density")
      .with_unit("kg/m^3")
      .positive()
      .by_default(1000.0)
      .describe("particle density, for the mass and the inertia");
  s.real("markers.d_eq_over_h")
      .positive()
      .by_default(16.0)
      .describe("resolution: volume-equivalent diameter over marker spacing");
  s.integer("filling.spheres")
      .at_least(1)
      .at_most(512)
      .by_default(std::int64_t{8})
      .describe("number of spheres in the multi-sphere filling");
  s.integer("filling.quality_cells")
      .at_least(20)
      .at_most(1000)
      .by_default(std::int64_t{200})
      .describe("sampling cells along the longest side for the filling's volume and inertia");
  return s;
}

Json vector_json(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}
Json matrix_json(const Mat3& m) {
  return Json::array({vector_json(m.row(0)), vector_json(m.row(1)), vector_json(m.row(2))});
}

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

Json mass_json(const MassProperties& m, double density) {
  Eigen::SelfAdjointEigenSolver<Mat3> principal(m.inertia_per_density * density);
  Json j;
  j["volume"] = m.volume;
  j["area"] = m.area;
  j["d_eq"] = m.d_eq();
  j["sphericity"] = m.sphericity();
  j["density"] = density;
  j["mass"] = density * m.volume;
  j["centre_of_mass"] = vector_json(m.centre_of_mass);
  j["inertia_tensor"] = matrix_json(m.inertia_per_density * density);
  j["principal_moments"] = vector_json(principal.eigenvalues());
  return j;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

void write_point_file(const std::filesystem::path& dir, const std::string& name, const Case& c,
                      const std::vector<std::pair<std::string, std::vector<double>>>& datasets,
                      const std::vector<XdmfAttribute>& attributes, long count) {
  Hdf5Writer h5(dir / (name + ".h5"), MPI_COMM_WORLD);
  h5.attribute("code_version", code_version());
  h5.attribute("date", utc_timestamp());
  h5.attribute("case", c.resolved_toml());
  const bool root = Runtime::rank() == 0;  // one copy of the points, from rank 0
  for (const auto& [dataset, values] : datasets) {
    const int columns = int(values.size() / std::max<long>(count, 1));
    h5.write_rows(dataset, root ? std::span<const double>(values) : std::span<const double>(),
                  columns);
  }
  h5.close();
  if (root)
    write_xdmf(dir / (name + ".xmf"), xdmf_point_set(name + ".h5", "/position", count, attributes));
}

int run_shape(const CommonOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const CaseFile file = CaseFile::load(options.case_file, options.overrides);
  const Case c = file.validate(shape_schema(file));
  if (options.print_config) {
    if (Runtime::rank() == 0) std::cout << c.resolved_toml();
    return 0;
  }
  if (options.output_dir.empty()) throw InputError("no output folder: pass -o DIR");
  const ShapePtr shape = make_shape(c);  // may reject a mesh file: before any output

  const double density = c.real("material.density");
  const MassProperties mass = shape->mass_properties();
  spdlog::info("{}: V = {:.6g} m^3, A = {:.6g} m^2, d_eq = {:.6g} m, sphericity {:.4f}",
               shape->kind(), mass.volume, mass.area, mass.d_eq(), mass.sphericity());

  Json summary;
  summary["provenance"] = provenance("shape", options.case_file);
  Json shape_json;
  shape_json["kind"] = shape->kind();
  for (const auto& [name, value] : shape->dimensions()) shape_json[name] = value;
  summary["shape"] = shape_json;
  summary["mass_properties"] = mass_json(mass, density);
  if (const auto* revolved = dynamic_cast<const RevolvedShape*>(shape.get())) {
    const MassProperties q = revolved->quadrature_mass_properties();
    summary["mass_properties"]["closed_form_vs_quadrature"] = {
        {"volume", relative_difference(mass.volume, q.volume)},
        {"area", relative_difference(mass.area, q.area)},
        {"inertia", (mass.inertia_per_density - q.inertia_per_density).norm() /
                        mass.inertia_per_density.norm()}};
  }

  // IBM markers.
  const double h = mass.d_eq() / c.real("markers.d_eq_over_h");
  const SurfaceMarkers markers = shape->surface_markers(h);
  double area_sum = 0;
  for (double a : markers.area) area_sum += a;
  const auto nearest = nearest_neighbour_distances(markers.position, h);
  double nn_min = 1e300, nn_max = 0, nn_mean = 0;
  for (double d : nearest) {
    nn_min = std::min(nn_min, d / h);
    nn_max = std::max(nn_max, d / h);
    nn_mean += d / h / nearest.size();
  }
  summary["markers"] = {
      {"count", markers.size()},
      {"spacing", h},
      {"d_eq_over_h", c.real("markers.d_eq_over_h")},
      {"area_sum", area_sum},
      {"area_sum_relative_error", relative_difference(area_sum, mass.area)},
      {"nearest_neighbour_over_h", {{"min", nn_min}, {"mean", nn_mean}, {"max", nn_max}}}};
  spdlog::info("{} markers at h = {:.4g} m; nearest neighbour {:.3f}h to {:.3f}h", markers.size(),
               h, nn_min, nn_max);

  // Multi-sphere filling.
  const int count = int(c.integer("filling.spheres"));
  const auto spheres = fill_with_spheres(*shape, count);
  const FillingQuality q = assess_filling(*shape, spheres, int(c.integer("filling.quality_cells")));
  summary["filling"] = {{"spheres", q.spheres},
                        {"volume_error", q.volume_error},
                        {"symmetric_difference", q.symmetric_difference},
                        {"inertia_error", q.inertia_error},
                        {"max_distance", q.max_distance},
                        {"max_distance_over_d_eq", q.max_distance / mass.d_eq()},
                        {"rms_distance", q.rms_distance},
                        {"rms_distance_over_d_eq", q.rms_distance / mass.d_eq()},
                        {"sampling_error", q.sampling_error}};
  spdlog::info(
      "{} spheres: volume error {:+.2f}%, inertia error {:.2f}%, envelope distance "
      "max {:.3f} d_eq, RMS {:.3f} d_eq",
      q.spheres, 100 * q.volume_error, 100 * q.inertia_error, q.max_distance / mass.d_eq(),
      q.rms_distance / mass.d_eq());

  // Output, only now that everything is computed.
  const auto dir = prepare_output_dir(options);
  write_point_file(dir, "markers", c,
                   {{"/position", flatten(markers.position)},
                    {"/normal", flatten(markers.normal)},
                    {"/area", markers.area}},
                   {{"normal", "/normal", 3}, {"area", "/area", 1}}, long(markers.size()));
  std::vector<Vec3> centres;
  std::vector<double> radii, diameters;
  for (const auto& s : spheres) {
    centres.push_back(s.centre);
    radii.push_back(s.radius);
    diameters.push_back(2 * s.radius);
  }
  write_point_file(dir, "spheres", c,
                   {{"/position", flatten(centres)}, {"/radius", radii}, {"/diameter", diameters}},
                   {{"radius", "/radius", 1}, {"diameter", "/diameter", 1}}, long(spheres.size()));
  summary["files"] = {"markers.h5", "markers.xmf", "spheres.h5", "spheres.xmf"};
  summary["wall_time"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (Runtime::rank() == 0) write_summary(dir, summary);
  spdlog::info("wrote {}", (dir / "summary.json").string());
  return 0;
}

}  // namespace

Command register_shape_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "shape",
      "mass properties, IBM markers and multi-sphere filling of a shape, with error "
      "figures");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*command, *options);
  return {command, [options] { return run_shape(*options); }};
}

}  // namespace shapeflow::cli

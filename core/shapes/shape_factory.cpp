#include "core/shapes/shape_factory.hpp"

#include "core/error.hpp"
#include "core/input/did_you_mean.hpp"
#include "core/shapes/mesh_shape.hpp"
#include "core/shapes/primitives.hpp"

namespace shapeflow {

namespace {

void declare_d_eq(Schema& s, const std::string& section) {
  s.real(section + ".d_eq").with_unit("m").positive().describe("volume-equivalent diameter");
}

void declare_aspect_ratio(Schema& s, const std::string& section, const std::string& meaning,
                          double minimum = 0.0) {
  auto& key = s.real(section + ".aspect_ratio").describe("aspect ratio: " + meaning);
  if (minimum > 0)
    key.at_least(minimum);
  else
    key.positive();
}

template <class T>
ShapePtr primitive(const Case& c, const std::string& section) {
  return std::make_unique<T>(
      T::from_d_eq(c.real(section + ".d_eq"), c.real(section + ".aspect_ratio")));
}

}  // namespace

const std::vector<ShapeStyle>& shape_styles() {
  static const std::vector<ShapeStyle> styles = {
      {"sphere", "a sphere of diameter d_eq",
       [](Schema& s, const std::string& section) { declare_d_eq(s, section); },
       [](const Case& c, const std::string& section) -> ShapePtr {
         return std::make_unique<Sphere>(Sphere::from_d_eq(c.real(section + ".d_eq")));
       }},
      {"spheroid", "an ellipsoid of revolution about z, prolate (aspect_ratio > 1) or oblate",
       [](Schema& s, const std::string& section) {
         declare_d_eq(s, section);
         declare_aspect_ratio(s, section, "polar over equatorial semi-axis, c/a");
       },
       primitive<Spheroid>},
      {"cylinder", "a circular cylinder along z: a disc (aspect_ratio < 1) or a fibre",
       [](Schema& s, const std::string& section) {
         declare_d_eq(s, section);
         declare_aspect_ratio(s, section, "length over diameter, H/(2R)");
       },
       primitive<Cylinder>},
      {"spherocylinder", "a cylinder with hemispherical caps along z",
       [](Schema& s, const std::string& section) {
         declare_d_eq(s, section);
         declare_aspect_ratio(s, section, "total length over diameter, (L + 2R)/(2R)", 1.0);
       },
       primitive<Spherocylinder>},
      {"mesh", "a closed triangulated surface from an STL, OFF, OBJ or PLY file",
       [](Schema& s, const std::string& section) {
         s.string(section + ".file").describe("surface mesh file, relative to the case file");
         s.real(section + ".scale")
             .positive()
             .by_default(1.0)
             .describe("factor from the file's units to metres");
         s.real(section + ".d_eq")
             .with_unit("m")
             .at_least(0.0)
             .by_default(0.0)
             .describe("rescale to this volume-equivalent diameter (0: keep the file's size)");
       },
       [](const Case& c, const std::string& section) -> ShapePtr {
         return std::make_unique<MeshShape>(c.resolve_path(section + ".file"),
                                            c.real(section + ".scale"), c.real(section + ".d_eq"),
                                            c.where(section + ".file") + ": " + section + ".file");
       }},
  };
  return styles;
}

std::vector<std::string> shape_kind_names() {
  std::vector<std::string> names;
  for (const auto& s : shape_styles()) names.push_back(s.name);
  return names;
}

void declare_shape_keys(Schema& schema, const CaseFile& file, const std::string& section) {
  const std::string key = section + ".kind";
  schema.string(key).one_of(shape_kind_names()).describe("particle shape");
  const auto kind = file.peek_string(key);
  if (!kind) return;  // validation reports the missing or mistyped kind
  for (const auto& style : shape_styles())
    if (style.name == *kind) {
      style.declare(schema, section);
      return;
    }
  std::string message = "unknown shape \"" + *kind + "\"";
  if (auto guess = nearest_name(*kind, shape_kind_names()))
    message += "; did you mean " + *guess + "?";
  message += " The shapes are:";
  for (const auto& style : shape_styles()) message += "\n  " + style.name + ": " + style.summary;
  file.fail(key, message);
}

ShapePtr make_shape(const Case& c, const std::string& section) {
  const std::string& kind = c.string(section + ".kind");
  for (const auto& style : shape_styles())
    if (style.name == kind) return style.make(c, section);
  c.fail(section + ".kind", "unknown shape \"" + kind + "\"");
}

}  // namespace shapeflow

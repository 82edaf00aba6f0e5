#pragma once
// Shapes chosen by name from the case file ([shape] kind = "..."), as LAMMPS chooses its styles:
// each kind declares the keys it needs and builds itself from a validated case.
#include <functional>
#include <string>
#include <vector>

#include "core/input/case_file.hpp"
#include "core/shapes/shape.hpp"

namespace shapeflow {

struct ShapeStyle {
  std::string name;
  std::string summary;
  std::function<void(Schema&, const std::string& section)> declare;
  std::function<ShapePtr(const Case&, const std::string& section)> make;
};

const std::vector<ShapeStyle>& shape_styles();
std::vector<std::string> shape_kind_names();

// Declares `section.kind` and the keys of the kind the file names. An unknown kind is an error
// that lists the known ones.
void declare_shape_keys(Schema& schema, const CaseFile& file, const std::string& section = "shape");

ShapePtr make_shape(const Case& c, const std::string& section = "shape");

}  // namespace shapeflow

#include "core/io/xdmf.hpp"

#include <fmt/format.h>

#include "core/io/atomic_file.hpp"

namespace shapeflow {

namespace {
std::string attribute_type(int components) {
  return components == 1 ? "Scalar" : components == 3 ? "Vector" : "Matrix";
}

std::string header() {
  return "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\">\n  <Domain>\n";
}
std::string footer() {
  return "  </Domain>\n</Xdmf>\n";
}

std::string data_item(const std::string& dims, const std::string& file, const std::string& set) {
  return fmt::format(
      "        <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{}:{}</DataItem>\n",
      dims, file, set);
}
}  // namespace

std::string xdmf_point_set(const std::string& h5, const std::string& position, long count,
                           const std::vector<XdmfAttribute>& attributes) {
  std::string xml = header();
  xml += "    <Grid Name=\"points\" GridType=\"Uniform\">\n";
  xml += fmt::format(
      "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
      "NodesPerElement=\"1\"/>\n",
      count);
  xml += "      <Geometry GeometryType=\"XYZ\">\n";
  xml += data_item(fmt::format("{} 3", count), h5, position);
  xml += "      </Geometry>\n";
  for (const auto& a : attributes) {
    xml += fmt::format("      <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n",
                       a.name, attribute_type(a.components));
    const std::string dims =
        a.components == 1 ? fmt::format("{}", count) : fmt::format("{} {}", count, a.components);
    xml += data_item(dims, h5, a.dataset);
    xml += "      </Attribute>\n";
  }
  xml += "    </Grid>\n" + footer();
  return xml;
}

std::string xdmf_rectilinear_grid(const std::string& h5, const std::string& x, const std::string& y,
                                  const std::string& z, long nx, long ny, long nz,
                                  const std::vector<XdmfAttribute>& cell_attributes) {
  std::string xml = header();
  xml += "    <Grid Name=\"field\" GridType=\"Uniform\">\n";
  xml += fmt::format("      <Topology TopologyType=\"3DRectMesh\" Dimensions=\"{} {} {}\"/>\n", nz,
                     ny, nx);
  xml += "      <Geometry GeometryType=\"VXVYVZ\">\n";
  xml += data_item(fmt::format("{}", nx), h5, x);
  xml += data_item(fmt::format("{}", ny), h5, y);
  xml += data_item(fmt::format("{}", nz), h5, z);
  xml += "      </Geometry>\n";
  for (const auto& a : cell_attributes) {
    xml += fmt::format("      <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n",
                       a.name, attribute_type(a.components));
    std::string dims = fmt::format("{} {} {}", nz - 1, ny - 1, nx - 1);
    if (a.components > 1) dims += fmt::format(" {}", a.components);
    xml += data_item(dims, h5, a.dataset);
    xml += "      </Attribute>\n";
  }
  xml += "    </Grid>\n" + footer();
  return xml;
}

void write_xdmf(const std::filesystem::path& path, const std::string& xml) {
  write_text_atomically(path, xml);
}

}  // namespace shapeflow

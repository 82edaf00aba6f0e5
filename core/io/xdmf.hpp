#pragma once
// XDMF 3 sidecars that let ParaView open our HDF5 files directly ("Xdmf3ReaderS").
#include <filesystem>
#include <string>
#include <vector>

namespace shapeflow {

struct XdmfAttribute {
  std::string name;     // shown in ParaView
  std::string dataset;  // path inside the HDF5 file, e.g. "/normal"
  int components = 1;   // 1: scalar, 3: vector, 4: quaternion (stored as a matrix)
};

// A set of points, e.g. IBM markers or sphere centres: `count` rows of "/position"-like data.
std::string xdmf_point_set(const std::string& h5_file_name, const std::string& position_dataset,
                           long count, const std::vector<XdmfAttribute>& attributes);

// A rectilinear grid (possibly stretched) given by its node coordinates per direction; cell data
// stored as [nz][ny][nx](components) datasets.
std::string xdmf_rectilinear_grid(const std::string& h5_file_name, const std::string& x_dataset,
                                  const std::string& y_dataset, const std::string& z_dataset,
                                  long nx_nodes, long ny_nodes, long nz_nodes,
                                  const std::vector<XdmfAttribute>& cell_attributes);

void write_xdmf(const std::filesystem::path& path, const std::string& xml);

}  // namespace shapeflow

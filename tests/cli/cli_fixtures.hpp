#pragma once
// Reading what a `shapeflow` run wrote, for the command tests (and aging a checkpoint).
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace shapeflow::test {

inline std::string read_text(const std::filesystem::path& file) {
  std::stringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

inline nlohmann::json read_summary(const std::filesystem::path& run) {
  return nlohmann::json::parse(std::ifstream(run / "summary.json"));
}

// A restarted run's summary counts the wall time of the runs before it: its wall_time less
// wall_time_since_restart is what the checkpoint it started from carried.
inline double wall_time_before_restart(const nlohmann::json& summary) {
  return summary["wall_time"].get<double>() - summary["wall_time_since_restart"].get<double>();
}

// The rows of a CSV file after its header, as numbers.
inline std::vector<std::vector<double>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    out.push_back(row);
  }
  return out;
}

// Replaces the root string attribute `name` of an HDF5 file: a checkpoint as an older code
// version wrote it.
inline void rewrite_string_attribute(const std::filesystem::path& file, const std::string& name,
                                     const std::string& value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0 || H5Adelete(f, name.c_str()) < 0)
    throw std::runtime_error("cannot rewrite " + name + " in " + file.string());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t written = H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
  if (written < 0) throw std::runtime_error("cannot write " + name + " in " + file.string());
}

}  // namespace shapeflow::test

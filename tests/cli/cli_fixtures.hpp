#pragma once
// Reading what a `shapeflow` run wrote, for the command tests.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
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

}  // namespace shapeflow::test

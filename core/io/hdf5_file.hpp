#pragma once
// HDF5 output through parallel HDF5 (MPI-IO): every rank passes its own part and the file holds one
// dataset for the whole, so a field or a particle set distributed over ranks goes to one file.
// The file is written under a partial name and renamed by close() (see atomic_file.hpp).
#include <hdf5.h>
#include <mpi.h>

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace shapeflow {

class Hdf5Writer {
 public:
  Hdf5Writer(const std::filesystem::path& path, MPI_Comm comm);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  // Attributes (the same value on every rank; a number is rank 0's): "name" on the root group,
  // "CD/form" on the group or dataset CD (a group is created when nothing of that name exists
  // yet). Collective.
  void attribute(const std::string& path, const std::string& value);
  void attribute(const std::string& path, double value);

  // A table of `columns` values per row; each rank gives its rows, stored one after the other in
  // rank order. Collective. A table with one column is stored as a 1-D dataset.
  void write_rows(const std::string& name, std::span<const double> local_rows, int columns);

  // One rank's box [start, start + count) of a structured field of size `global` (slowest index
  // first) with `components` values per cell. Collective.
  void write_block(const std::string& name, const std::array<hsize_t, 3>& global,
                   const std::array<hsize_t, 3>& start, const std::array<hsize_t, 3>& count,
                   int components, std::span<const double> local);

  // Closes the file and renames it to its final name. Collective.
  void close();

  const std::filesystem::path& path() const { return path_; }

 private:
  hid_t open_or_create_object(const std::string& object);
  void write_attribute(const std::string& path, hid_t type, const void* value);
  void write_dataset(const std::string& name, const std::vector<hsize_t>& global,
                     const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
                     const double* data);
  std::filesystem::path path_;
  MPI_Comm comm_;
  hid_t file_ = -1;
};

// A dataset read back in full (serial); used by tests and readers of our own files.
struct Hdf5Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};
Hdf5Dataset read_hdf5_dataset(const std::filesystem::path& file, const std::string& name);
std::string read_hdf5_string_attribute(const std::filesystem::path& file, const std::string& name);
double read_hdf5_attribute(const std::filesystem::path& file, const std::string& name);
// The same, or `absent` when the file has no such attribute (one that a later version added).
double read_hdf5_attribute_or(const std::filesystem::path& file, const std::string& name,
                              double absent);
// Our versioned files carry root attributes `format` and `version`: throws InputError naming the
// file when `format` is not `format_name` ("is not a <what>") or the version is not `version`.
void require_hdf5_format(const std::filesystem::path& file, const std::string& format_name,
                         int version, const std::string& what);
// Whether a dataset or group of that path exists.
bool hdf5_has_object(const std::filesystem::path& file, const std::string& name);

}  // namespace shapeflow

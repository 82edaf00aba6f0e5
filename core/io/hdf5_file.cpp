#include "core/io/hdf5_file.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/atomic_file.hpp"

namespace shapeflow {

namespace {
void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: " + what + " failed");
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: " + what + " failed");
  return id;
}
}  // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& path, MPI_Comm comm)
    : path_(path), comm_(comm) {
  const hid_t access = check_id(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate");
  check(H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
  file_ = H5Fcreate(partial_path(path).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (file_ < 0) throw Error("could not create " + partial_path(path).string());
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(file_);
}

namespace {
// "CD/form" names the attribute "form" of the object "CD"; a plain name is on the root group.
std::pair<std::string, std::string> split_attribute_path(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return {"/", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

// H5Lexists on "a/b" fails (loudly) when "a" is missing: test each prefix in turn.
bool link_exists(hid_t file, const std::string& path) {
  for (auto slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
  }
}
}  // namespace

hid_t Hdf5Writer::open_or_create_object(const std::string& object) {
  if (object == "/") return H5Oopen(file_, "/", H5P_DEFAULT);
  if (link_exists(file_, object))
    return check_id(H5Oopen(file_, object.c_str(), H5P_DEFAULT), "opening " + object);
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t group = H5Gcreate2(file_, object.c_str(), links, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(links);
  return check_id(group, "creating group " + object);
}

void Hdf5Writer::write_attribute(const std::string& path, hid_t type, const void* value) {
  const auto [object_name, name] = split_attribute_path(path);
  const hid_t object = open_or_create_object(object_name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr < 0 ? -1 : H5Awrite(attr, type, value);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(object);
  check(status, "writing attribute " + path);
}

void Hdf5Writer::attribute(const std::string& path, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  try {
    write_attribute(path, type, value.c_str());
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void Hdf5Writer::attribute(const std::string& path, double value) {
  // Parallel HDF5 wants one value on every rank; a clock or a rank's sum may differ in the last
  // digits, so rank 0's is the file's.
  MPI_Bcast(&value, 1, MPI_DOUBLE, 0, comm_);
  write_attribute(path, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Writer::write_dataset(const std::string& name, const std::vector<hsize_t>& global,
                               const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
                               const double* data) {
  const int rank = static_cast<int>(global.size());
  const hid_t file_space = H5Screate_simple(rank, global.data(), nullptr);
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);  // "/particles/id" creates "/particles"
  const hid_t dataset = check_id(H5Dcreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, file_space,
                                            links, H5P_DEFAULT, H5P_DEFAULT),
                                 "creating dataset " + name);
  H5Pclose(links);
  hsize_t global_size = 1;
  for (auto g : global) global_size *= g;
  if (global_size == 0) {  // an empty dataset: nothing to write, on any rank
    H5Dclose(dataset);
    H5Sclose(file_space);
    return;
  }
  const hid_t memory_space = H5Screate_simple(rank, count.data(), nullptr);
  hsize_t local_size = 1;
  for (auto c : count) local_size *= c;
  if (local_size == 0) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory_space);
  } else {
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(),
                              nullptr),
          "selecting " + name);
  }
  const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
  const double nothing = 0;  // HDF5 wants a buffer even when this rank writes nothing
  check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, transfer,
                 local_size == 0 ? &nothing : data),
        "writing dataset " + name);
  H5Pclose(transfer);
  H5Sclose(memory_space);
  H5Dclose(dataset);
  H5Sclose(file_space);
}

void Hdf5Writer::write_rows(const std::string& name, std::span<const double> local_rows,
                            int columns) {
  if (columns <= 0 || local_rows.size() % columns != 0)
    throw Error("write_rows(" + name + "): data is not a whole number of rows");
  unsigned long long local = local_rows.size() / columns, offset = 0, total = 0;
  MPI_Exscan(&local, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  MPI_Allreduce(&local, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  if (columns == 1)
    write_dataset(name, {total}, {offset}, {local}, local_rows.data());
  else
    write_dataset(name, {total, hsize_t(columns)}, {offset, 0}, {local, hsize_t(columns)},
                  local_rows.data());
}

void Hdf5Writer::write_block(const std::string& name, const std::array<hsize_t, 3>& global,
                             const std::array<hsize_t, 3>& start,
                             const std::array<hsize_t, 3>& count, int components,
                             std::span<const double> local) {
  const hsize_t expected = count[0] * count[1] * count[2] * components;
  if (local.size() != expected) throw Error("write_block(" + name + "): wrong local size");
  std::vector<hsize_t> g(global.begin(), global.end()), s(start.begin(), start.end()),
      c(count.begin(), count.end());
  if (components > 1) {
    g.push_back(components);
    s.push_back(0);
    c.push_back(components);
  }
  write_dataset(name, g, s, c, local.data());
}

void Hdf5Writer::close() {
  if (file_ < 0) return;
  check(H5Fclose(file_), "closing " + partial_path(path_).string());
  file_ = -1;
  MPI_Barrier(comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) commit_partial(path_);
  MPI_Barrier(comm_);
}

Hdf5Dataset read_hdf5_dataset(const std::filesystem::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("could not open " + file.string());
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw Error(file.string() + " has no dataset " + name);
  }
  const hid_t space = H5Dget_space(d);
  Hdf5Dataset out;
  out.dims.resize(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
  out.values.resize(H5Sget_simple_extent_npoints(space));
  const herr_t status =
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  check(status, "reading " + name + " from " + file.string());
  return out;
}

namespace {
// Opens an attribute ("name" on the root group, "group/name" on an object) of a file, hands it to
// `read` and closes both, also when `read` throws.
template <class Read>
auto with_root_attribute(const std::filesystem::path& file, const std::string& name, Read read) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("could not open " + file.string());
  const auto [object_name, attribute_name] = split_attribute_path(name);
  const hid_t a = object_name == "/" || link_exists(f, object_name)
                      ? H5Aopen_by_name(f, object_name.c_str(), attribute_name.c_str(), H5P_DEFAULT,
                                        H5P_DEFAULT)
                      : -1;
  if (a < 0) {
    H5Fclose(f);
    throw Error(file.string() + " has no attribute " + name);
  }
  struct Close {
    hid_t f, a;
    ~Close() {
      H5Aclose(a);
      H5Fclose(f);
    }
  } close{f, a};
  return read(a);
}
}  // namespace

std::string read_hdf5_string_attribute(const std::filesystem::path& file, const std::string& name) {
  return with_root_attribute(file, name, [](hid_t a) {
    const hid_t type = H5Aget_type(a);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(a, type, value.data());
    H5Tclose(type);
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  });
}

void require_hdf5_format(const std::filesystem::path& file, const std::string& format_name,
                         int version, const std::string& what) {
  std::string format;
  try {
    format = read_hdf5_string_attribute(file, "format");
  } catch (const Error&) {
  }
  if (format != format_name) throw InputError(file.string() + " is not a " + what);
  const double found = read_hdf5_attribute(file, "version");
  if (found != version)
    throw InputError(
        fmt::format("{}: {} version {} is not known to this build (it reads version {})",
                    file.string(), what, found, version));
}

bool hdf5_has_object(const std::filesystem::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("could not open " + file.string());
  const bool found = link_exists(f, name);
  H5Fclose(f);
  return found;
}

double read_hdf5_attribute(const std::filesystem::path& file, const std::string& name) {
  return with_root_attribute(file, name, [&](hid_t a) {
    double value = 0;
    check(H5Aread(a, H5T_NATIVE_DOUBLE, &value),
          "reading attribute " + name + " from " + file.string());
    return value;
  });
}

double read_hdf5_attribute_or(const std::filesystem::path& file, const std::string& name,
                              double absent) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw Error("could not open " + file.string());
  const auto [object_name, attribute_name] = split_attribute_path(name);
  const bool found =
      (object_name == "/" || link_exists(f, object_name)) &&
      H5Aexists_by_name(f, object_name.c_str(), attribute_name.c_str(), H5P_DEFAULT) > 0;
  H5Fclose(f);
  return found ? read_hdf5_attribute(file, name) : absent;
}

}  // namespace shapeflow

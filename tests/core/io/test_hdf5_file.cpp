// Parallel HDF5: rows and blocks from each rank land in one file, in rank order.
#include <gtest/gtest.h>
#include <mpi.h>

#include "core/io/hdf5_file.hpp"
#include "core/io/xdmf.hpp"
#include "core/runtime/runtime.hpp"

namespace shapeflow {
namespace {

std::filesystem::path shared_dir() {
  // The same folder on every rank: made by rank 0.
  const auto dir = std::filesystem::temp_directory_path() / "shapeflow-test-hdf5";
  if (Runtime::rank() == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

TEST(Hdf5Writer, RowsFromEveryRankInRankOrder) {
  const auto dir = shared_dir();
  const int rank = Runtime::rank(), size = Runtime::size();
  // Rank r owns r + 1 rows of (r, k, 10 r + k).
  std::vector<double> rows;
  for (int k = 0; k <= rank; ++k)
    rows.insert(rows.end(), {double(rank), double(k), 10.0 * rank + k});
  {
    Hdf5Writer h5(dir / "rows.h5", MPI_COMM_WORLD);
    h5.attribute("code_version", "test");
    h5.attribute("time", 1.5);
    h5.attribute("clock", 7.0 + rank);  // differs per rank, as a wall clock does: rank 0's kept
    h5.write_rows("/rows", rows, 3);
    EXPECT_FALSE(std::filesystem::exists(dir / "rows.h5"));  // still under its partial name
    h5.close();
  }
  if (rank == 0) {
    const auto data = read_hdf5_dataset(dir / "rows.h5", "/rows");
    const long total = long(size) * (size + 1) / 2;
    ASSERT_EQ(data.dims, (std::vector<hsize_t>{hsize_t(total), 3}));
    long row = 0;
    for (int r = 0; r < size; ++r)
      for (int k = 0; k <= r; ++k, ++row) {
        EXPECT_EQ(data.values[3 * row], r);
        EXPECT_EQ(data.values[3 * row + 2], 10.0 * r + k);
      }
    EXPECT_EQ(read_hdf5_string_attribute(dir / "rows.h5", "code_version"), "test");
    // An attribute a later version added: its value when present, the fallback when not.
    EXPECT_EQ(read_hdf5_attribute_or(dir / "rows.h5", "time", -1), 1.5);
    EXPECT_EQ(read_hdf5_attribute(dir / "rows.h5", "clock"), 7.0);
    EXPECT_EQ(read_hdf5_attribute_or(dir / "rows.h5", "added_later", -1), -1);
    EXPECT_EQ(read_hdf5_attribute_or(dir / "rows.h5", "/no_such_group/time", -1), -1);
  }
}

TEST(Hdf5Writer, StructuredFieldSplitOverRanks) {
  const auto dir = shared_dir();
  const int rank = Runtime::rank(), size = Runtime::size();
  const hsize_t nz = 2 * size, ny = 3, nx = 4;
  // Each rank owns two z-planes; the value encodes the global index.
  std::vector<double> local;
  for (hsize_t k = 0; k < 2; ++k)
    for (hsize_t j = 0; j < ny; ++j)
      for (hsize_t i = 0; i < nx; ++i)
        for (int c = 0; c < 3; ++c) local.push_back(((2 * rank + k) * ny + j) * nx + i + 0.1 * c);
  Hdf5Writer h5(dir / "field.h5", MPI_COMM_WORLD);
  h5.write_block("/velocity", {nz, ny, nx}, {hsize_t(2 * rank), 0, 0}, {2, ny, nx}, 3, local);
  h5.close();
  if (rank == 0) {
    const auto data = read_hdf5_dataset(dir / "field.h5", "/velocity");
    ASSERT_EQ(data.dims, (std::vector<hsize_t>{nz, ny, nx, 3}));
    for (std::size_t n = 0; n < data.values.size(); ++n)
      EXPECT_DOUBLE_EQ(data.values[n], double(n / 3) + 0.1 * (n % 3));
    const std::string xml = xdmf_rectilinear_grid("field.h5", "/x", "/y", "/z", nx + 1, ny + 1,
                                                  nz + 1, {{"velocity", "/velocity", 3}});
    EXPECT_NE(xml.find("Dimensions=\"" + std::to_string(nz) + " 3 4 3\""), std::string::npos)
        << xml;
  }
}

}  // namespace
}  // namespace shapeflow

#pragma once
// DEM output: particle snapshots (HDF5 + XDMF, with a time series file for ParaView), the
// energies time series (CSV) and checkpoints (HDF5) to restart from.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dem/system.hpp"

namespace shapeflow::dem {

// particles_NNNNNN.h5 / .xmf: position, velocity, angular velocity (world), orientation as a
// quaternion (w, x, y, z) and as the body axes in the world frame (for glyphs), id and type.
// `series` collects the snapshots; particles.xmf, rewritten atomically, lists them for ParaView.
struct SnapshotSeries {
  std::vector<std::pair<double, std::string>> snapshots;  // time, file
};
void write_snapshot(const std::filesystem::path& dir, const DemSystem& system,
                    const std::string& case_text, SnapshotSeries& series);
// The snapshots an earlier run wrote into `dir` up to `time` (particles_000000.h5 on, while they
// run on with their times): a restart into the same folder continues the series after them
// instead of writing over them.
SnapshotSeries snapshots_until(const std::filesystem::path& dir, double time);

class EnergyLog {
 public:
  explicit EnergyLog(const std::filesystem::path& path);  // writes under the partial name
  void write(const DemSystem& system);
  void close();  // renames to the final name

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  bool writer_ = false;  // rank 0 writes; every rank computes the energies
};

// `wall_time`, when given, is the run's wall time so far (its cost over restarts), stored as the
// root attribute of that name. Collective.
void write_checkpoint(const std::filesystem::path& path, DemSystem& system,
                      const std::string& case_text, std::optional<double> wall_time = std::nullopt);
// Replaces the particles and the state of `system` (built from the same case) by the checkpoint's.
void read_checkpoint(const std::filesystem::path& path, DemSystem& system);

}  // namespace shapeflow::dem

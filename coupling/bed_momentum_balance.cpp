#include "coupling/bed_momentum_balance.hpp"

#include <mpi.h>

#include <cmath>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"

namespace shapeflow::coupling {

namespace {
// The axis a wall faces along (its normal's largest component).
int facing_axis(const dem::Wall& wall) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(wall.normal(k)) > std::abs(wall.normal(axis))) axis = k;
  return axis;
}
}  // namespace

BedMomentumBalance::BedMomentumBalance(dem::DemSystem& dem, double area)
    : area_(area), time_(dem.time()) {
  dem.take_wall_impulses();
  momentum_ = dem.energies().momentum.z();
}

MomentumBalanceReading BedMomentumBalance::read(dem::DemSystem& dem, double weight_per_area) {
  const std::vector<Vec3> impulses = dem.take_wall_impulses();
  const double momentum = dem.energies().momentum.z();
  MomentumBalanceReading r;
  const double interval = dem.time() - time_;
  if (interval > 0) {
    for (std::size_t w = 0; w < impulses.size(); ++w)
      r.walls(facing_axis(dem.walls()[w])) += impulses[w].z() / (interval * area_);
    r.acceleration = (momentum - momentum_) / (interval * area_);
    r.gas = r.acceleration + weight_per_area - r.walls.sum();
  }
  time_ = dem.time();
  momentum_ = momentum;
  return r;
}

void BedMomentumBalance::write_state(Hdf5Writer& h5) const {
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  h5.write_rows("/momentum_balance",
                rank == 0 ? std::vector<double>{time_, momentum_} : std::vector<double>{}, 1);
}

void BedMomentumBalance::read_state(const std::filesystem::path& file, const dem::DemSystem& dem) {
  if (!hdf5_has_object(file, "/momentum_balance")) {
    time_ = dem.time();
    momentum_ = dem.energies().momentum.z();
    return;
  }
  const Hdf5Dataset rows = read_hdf5_dataset(file, "/momentum_balance");
  if (rows.values.size() != 2)
    throw InputError(file.string() + ": its momentum balance is not two values");
  time_ = rows.values[0];
  momentum_ = rows.values[1];
}

}  // namespace shapeflow::coupling

#pragma once
// The particles' vertical momentum balance in a bed, per area A of the distributor, each term a
// mean over the interval between two readings (Pa):
//   acceleration = gas + walls_x + walls_y + walls_z - weight,
// where the walls' terms are the upward forces of the walls normal to x, y and z on the
// particles (the distributor's normal force, the side walls' and the front and back plates'
// friction), weight the particles' weight less their buoyancy, and gas, the rest, the gas's
// upward force less that buoyancy: what the pressure drop over the bed carries (Kunii &
// Levenspiel 1991, Fluidization Engineering, ch. 3). A bed whose walls carry part of its weight
// (Janssen's silo) shows it in the walls' terms.
#include <filesystem>

#include "core/math.hpp"
#include "dem/system.hpp"

namespace shapeflow {
class Hdf5Writer;
}

namespace shapeflow::coupling {

struct MomentumBalanceReading {
  Vec3 walls = Vec3::Zero();  // by the direction of the walls' normals
  double acceleration = 0;    // the rate of the particles' upward momentum
  double gas = 0;
};

class BedMomentumBalance {
 public:
  // Starts the first interval now, over `area`; gravity along -z. Collective.
  BedMomentumBalance(dem::DemSystem& dem, double area);
  // The means since the previous reading (or the start); starts the next interval.
  // `weight_per_area`: the particles' weight less their buoyancy over the area. Collective.
  MomentumBalanceReading read(dem::DemSystem& dem, double weight_per_area);

  // The interval's start, so that a restart continues it (the DEM's checkpoint keeps the walls'
  // impulses since). Collective.
  void write_state(Hdf5Writer& h5) const;
  // A checkpoint from before the balance existed starts a new interval at its time. Collective.
  void read_state(const std::filesystem::path& file, const dem::DemSystem& dem);

 private:
  double area_;
  double time_, momentum_;  // at the interval's start
};

}  // namespace shapeflow::coupling

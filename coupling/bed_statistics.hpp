#pragma once
// What a fluidized-bed experiment measures (van Wachem et al. 2001), read from the coupled run:
//   - the gas's pressure above its own hydrostatic pressure, averaged over the column's cross
//     section (a quasi-2D bed's wall tap sees the same within the cell), at a probe height and at
//     the distributor (the pressure drop over the bed; below the lowest cells' centres as the
//     particles feel it: bed_statistics.cpp), both against the outflow's plane;
//   - the bed height: the height below which a given fraction of the particle centres lie;
// and, averaged over samples from the statistics' start:
//   - the void fraction, averaged over the depth (a map of width by height) and over the cross
//     section (a profile over height);
//   - the orientation of the elongated particles: the distribution of |cos theta|, theta the angle
//     of the symmetry axis (body z, design.md) to the vertical, and the mean |direction cosines|
//     with x, y and z (1/2 each for random orientations, the distribution then uniform).
#include <array>
#include <filesystem>
#include <vector>

#include "coupling/kernel_pressure_gradient.hpp"
#include "coupling/void_fraction.hpp"
#include "dem/system.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow {
class Hdf5Writer;
}

namespace shapeflow::coupling {

struct BedReading {
  double probe_pressure = 0;  // Pa over the gas's hydrostatic, at the probe height
  double pressure_drop = 0;   // Pa, the same at the distributor
  double bed_height = 0;      // m
  double mean_height = 0;     // of the particle centres, m
  double mean_abs_cos_z = 0;  // of the elongated particles' axes with the vertical (0: none)
};

struct BedAverages {
  std::vector<double> height, voidage;              // the profile over z (cell centres)
  std::vector<double> map;                          // nz rows of nx depth-averaged voidages
  std::vector<double> cosine_bins, cosine_density;  // |cos theta| bin centres, probability density
  Vec3 mean_direction_cosine = Vec3::Zero();        // |a . e_x|, |a . e_y|, |a . e_z|
  double oriented_per_sample = 0;                   // elongated particles per sample
  long samples = 0;
};

class BedStatistics {
 public:
  static constexpr int cosine_bin_count = 10;
  // Gravity along -z of magnitude `gravity`; `height_fraction` of the centres lie below the bed
  // height.
  BedStatistics(const flow::StaggeredGrid& grid, double gas_density, double gravity,
                double probe_height, double height_fraction);
  // Model A's particles feel the pressure below the lowest centres (interpolated, the default)
  // or not (kernel: the side contributes no gradient); the pressure drop reads as they do.
  void set_pressure_force(PressureForce form) { pressure_force_ = form; }
  // Collective.
  BedReading read(const flow::NavierStokes& flow, const dem::DemSystem& dem) const;
  // One sample of the time averages. Collective.
  void accumulate(const VoidFraction& voidage, const dem::DemSystem& dem);
  long samples() const { return samples_; }
  BedAverages averages() const;

  void write_state(Hdf5Writer& h5) const;  // collective
  void read_state(const std::filesystem::path& file);
  // statistics.h5 (/voidage_profile, /voidage_map, /orientation), voidage_profile.csv and
  // orientation.csv, under temporary names. Collective.
  void write(const std::filesystem::path& dir) const;

 private:
  double below_lowest_centres(const flow::NavierStokes& flow, double lowest, double next) const;
  double bed_height(const dem::DemSystem& dem, double* mean) const;
  double mean_abs_cos_z(const dem::DemSystem& dem) const;

  const flow::StaggeredGrid& grid_;
  double density_, gravity_, probe_height_, height_fraction_;
  PressureForce pressure_force_ = PressureForce::interpolated;
  long samples_ = 0;
  std::vector<double> map_sums_;  // nz x nx
  // cosine bins, then sums of |a.x|, |a.y|, |a.z| and the count of oriented particles
  std::array<double, cosine_bin_count + 4> orientation_sums_{};
};

}  // namespace shapeflow::coupling

#pragma once
// One direction of the Cartesian grid: the cell faces x_0 < x_1 < ... < x_n, uniform or stretched
// (a uniform block around the body, geometric stretching outside).
#include <string>
#include <vector>

namespace shapeflow::flow {

class Axis {
 public:
  Axis() = default;
  explicit Axis(std::vector<double> faces, bool periodic = false);

  static Axis uniform(double lower, double upper, int cells, bool periodic = false);
  // A block [block_lower, block_upper] of uniform spacing h, and outside it cells that grow by
  // `ratio` each (at most) up to the ends; the end cells are adjusted to land on lower and upper.
  static Axis stretched(double lower, double upper, double block_lower, double block_upper,
                        double h, double ratio);
  // Cells clustered at both ends (a channel's walls): faces
  //   x_i = lower + L/2 (1 + tanh(beta (2i/n - 1)) / tanh(beta)),
  // symmetric, finest at the ends; beta > 0 (larger: finer at the walls).
  static Axis wall_refined(double lower, double upper, int cells, double beta);

  int cells() const { return int(faces_.size()) - 1; }
  bool periodic() const { return periodic_; }
  double lower() const { return faces_.front(); }
  double upper() const { return faces_.back(); }
  double length() const { return upper() - lower(); }
  double face(int i) const { return faces_[i]; }
  double centre(int i) const { return 0.5 * (faces_[i] + faces_[i + 1]); }
  double width(int i) const { return faces_[i + 1] - faces_[i]; }
  const std::vector<double>& faces() const { return faces_; }

  // Distances across the periodic seam: width and centre of a cell index outside [0, n) wrapped.
  double width_wrapped(int i) const;
  double centre_wrapped(int i) const;  // shifted by the period, so that it is monotone in i

  // Grid quality: the largest ratio of neighbouring widths, the smallest and largest width.
  double largest_growth() const;
  double smallest_width() const;
  double largest_width() const;

 private:
  std::vector<double> faces_{0.0, 1.0};
  bool periodic_ = false;
};

}  // namespace shapeflow::flow

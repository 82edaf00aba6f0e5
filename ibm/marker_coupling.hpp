#pragma once
// Interpolation of one staggered velocity component to Lagrangian markers and spreading of
// marker forces back, with a regularised delta kernel (Peskin 2002):
//   U(X) = sum_x u(x) delta_h(x - X) V_x,        f(x) += sum_l G_l delta_h(x - X_l),
// delta_h(x) = prod_d phi(x_d / h_d) / h_d, h_d the local spacing of the component's nodes.
// Each rank visits only the nodes it owns; the marker sums are added over the ranks (every rank
// then holds all markers' values), so a marker whose kernel straddles ranks is handled by each
// for its part.
#include <array>
#include <vector>

#include "core/math.hpp"
#include "flow/staggered_grid.hpp"
#include "ibm/kernels/delta_kernel.hpp"

namespace shapeflow::ibm {

class MarkerCoupling {
 public:
  MarkerCoupling(const flow::StaggeredGrid& grid, const DeltaKernel& kernel)
      : grid_(grid), kernel_(kernel) {}

  // The kernel stencils of the markers for component c, on this rank's owned nodes.
  void locate(int c, const std::vector<Vec3>& markers);
  std::size_t markers() const { return markers_; }

  // sum_x u(x) prod_d phi_d at every marker (summed over the ranks).
  std::vector<double> interpolate(int c, Vec field) const;
  // field(x) += sum_l amount_l delta_h(x - X_l) on the owned nodes (prescribed boundary faces
  // excepted).
  void spread(int c, const std::vector<double>& amount, Vec field) const;
  // The same with a unit amount at every marker: the markers' kernel density c(x), interpolated
  // back to each marker: sigma_l = sum_k sum_x delta_h(x - X_k) delta_h(x - X_l) V_x.
  std::vector<double> overlap(int c) const;
  // The spectral radius of B D (B = interpolate after spread, D = diag(scale)) by power
  // iteration: the factor by which a forcing pass can amplify the slip's worst mode.
  double forcing_spectral_radius(int c, const std::vector<double>& scale,
                                 int iterations = 60) const;

 private:
  struct Entry {
    int marker;
    std::array<int, 3> node;
    double weight;          // prod_d phi_d
    double inverse_volume;  // 1 / prod_d h_d
  };
  const flow::StaggeredGrid& grid_;
  const DeltaKernel& kernel_;
  std::array<std::vector<Entry>, 3> entries_;
  std::size_t markers_ = 0;
};

}  // namespace shapeflow::ibm

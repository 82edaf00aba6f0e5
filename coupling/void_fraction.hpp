#pragma once
// The void fraction of volume-averaged CFD/DEM (issue 8): each particle's volume spread over the
// cells around it with a smoothing kernel wider than a cell, so that the field does not jump as a
// particle crosses a face. A clump spreads its true volume (the shape's, not its spheres' union)
// over its sub-spheres in proportion to their volumes, so that an elongated particle fills the
// cells along its length. The kernel is separable,
//   K(x) = prod_d k((x_d - x_p,d) / b) / b,   k(s) = (1 + cos(pi s)) / 2 on |s| <= 1,
// integrated exactly over each cell (its antiderivative (s + sin(pi s)/pi) / 2), so the weights of
// a particle sum to one to rounding on any grid; the part beyond a wall is mirrored back into the
// domain, across a periodic side it wraps. Spaced b apart, copies of k sum to one (a partition of
// unity): a lattice of spacing b gives a uniform field. The total solid volume is the particles'
// to rounding; a cell's solid fraction above 1 - minimum_voidage is held there (counted, and it
// breaks the conservation, so the count is reported).
#include <array>

#include "core/math.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "dem/particle_type.hpp"
#include "flow/field_access.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling {

class VoidFraction {
 public:
  // `half_width` b of the kernel: at least a cell's width (wider than a cell), and at most the
  // grid's two ghost layers' width, where every rank's particles reach.
  VoidFraction(const flow::StaggeredGrid& grid, double half_width, double minimum_voidage = 0.2);
  ~VoidFraction();
  VoidFraction(const VoidFraction&) = delete;
  VoidFraction& operator=(const VoidFraction&) = delete;

  void clear();
  // A sphere of `volume` at x, in this rank's cells.
  void add_sphere(const Vec3& x, double volume);
  // A particle of `type` at x with orientation q: its volume over its sub-spheres.
  void add_particle(const dem::ParticleType& type, const Vec3& x, const Quat& q);
  // The kernel's transpose: the mean of a cell field over the particle's volume as the kernel
  // spreads it, sum_c w_c f_c with the weights add_particle uses (ghosted values, this rank's
  // particles). Summed over the particles, V_p times it is sum_c (1 - eps_c) V_c f_c exactly
  // (without held cells): the pressure-gradient force of a conservative model A
  // (coupling/kernel_pressure_gradient.hpp). Independent of clear()/assemble().
  double kernel_mean(const dem::ParticleType& type, const Vec3& x, const Quat& q,
                     const flow::LocalField& field) const;
  // The same of three fields at once (a vector's components), the weights found once.
  Vec3 kernel_mean(const dem::ParticleType& type, const Vec3& x, const Quat& q,
                   const std::array<const flow::LocalField*, 3>& fields) const;
  // Sums the contributions held as ghosts into their owners; then the fields are read.
  // Collective.
  void assemble();
  // Per cell (global vectors, after assemble()).
  Vec solid_fraction() const { return solid_; }
  Vec voidage() const { return voidage_; }
  // sum over the cells of the solid fraction times the cell volume. Collective.
  double total_solid_volume() const;
  // Cells held at the minimum voidage at the last assemble(), over all ranks.
  long clamped() const { return clamped_; }
  double half_width() const { return half_width_; }

 private:
  struct Weights {  // along one direction: cells first .. first + count - 1
    int first = 0, count = 0;
    std::array<double, 8> w{};
  };
  Weights weights(int d, double x) const;
  std::array<Weights, 3> sphere_weights(const Vec3& x) const;  // checked to lie in the ghosts
  // Adds scale times the kernel's mean of each of `count` fields at x to means[0 .. count - 1].
  void add_sphere_means(const Vec3& x, double scale, const flow::LocalField* const* fields,
                        int count, double* means) const;
  template <int N>
  std::array<double, N> particle_means(const dem::ParticleType& type, const Vec3& x, const Quat& q,
                                       const std::array<const flow::LocalField*, N>& fields) const;

  const flow::StaggeredGrid& grid_;
  double half_width_, minimum_voidage_;
  Vec local_ = nullptr, solid_ = nullptr, voidage_ = nullptr;
  PetscScalar*** volume_ = nullptr;  // solid volume per cell, ghosted, while adding
  long clamped_ = 0;
};

}  // namespace shapeflow::coupling

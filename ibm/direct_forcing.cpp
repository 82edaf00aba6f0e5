#include "ibm/direct_forcing.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"

namespace shapeflow::ibm {

DirectForcing::DirectForcing(const flow::StaggeredGrid& grid, const flow::FlowSettings& flow,
                             ImmersedBody body, const std::string& kernel,
                             const ForcingSettings& forcing)
    : flow::NavierStokes(grid, flow),
      body_(std::move(body)),
      kernel_(make_delta_kernel(kernel)),
      forcing_(forcing),
      coupling_(grid, *kernel_) {
  if (forcing_.iterations < 1) throw InputError("ibm: at least one forcing iteration is needed");
  if (forcing_.max_iterations != 0 && forcing_.max_iterations < forcing_.iterations)
    throw InputError("ibm: the most forcing passes must not be fewer than the least");
  if (!(forcing_.pass_tolerance >= 0))
    throw InputError("ibm: the forcing passes' tolerance must not be negative");
  if (!(forcing_.relaxation > 0 && forcing_.relaxation < 2))
    throw InputError("ibm: the relaxation must lie in (0, 2), the stability range of the forcing");
}

void DirectForcing::locate() {
  std::vector<Vec3> at(body_.size());
  for (std::size_t l = 0; l < body_.size(); ++l) at[l] = body_.marker_position(l);
  for (int c = 0; c < 3; ++c) {
    coupling_.locate(c, at);
    if (forcing_.self_scaling) {
      const std::vector<double> sigma = coupling_.overlap(c);
      scale_[c].resize(sigma.size());
      for (std::size_t l = 0; l < sigma.size(); ++l) {
        if (!(sigma[l] > 0))
          throw Error("ibm: marker " + std::to_string(l) + " touches no grid node of component " +
                      std::to_string(c) + " (outside the grid?)");
        scale_[c][l] = forcing_.relaxation / sigma[l];
      }
    } else {
      const double h = grid().axis(0).smallest_width();
      scale_[c].assign(body_.size(), forcing_.fixed_volume > 0 ? forcing_.fixed_volume : h * h * h);
    }
  }
  located_ = true;
}

// The passes act on the explicit predictor u~ (Uhlmann 2005; Kempe & Froehlich 2012): the
// forcing that brings u~ to the body velocity at the markers goes into the implicit viscous
// solve, so that at a steady state the no-slip condition holds whatever the time step (forcing
// the solved u* instead leaves an error of order dt nu / h^2 in the stresses).
void DirectForcing::add_body_forcing() {
  if (!located_) locate();
  const double dt = settings().time_step;
  Vec3 momentum = Vec3::Zero(), angular = Vec3::Zero();
  slip_after_forcing_ = 0;
  last_change_ = 0;
  const int most = std::max(forcing_.iterations, forcing_.max_iterations);
  int passes = 0;
  bool at_limit = false;
  if (!increment_) PETSC_CHECK(DMCreateGlobalVector(grid().dm(), increment_.out()));
  for (int c = 0; c < 3; ++c) {
    Vec predictor = explicit_predictor(c);
    PETSC_CHECK(VecSet(increment_, 0.0));
    std::vector<double> target(body_.size()), amount(body_.size());
    for (std::size_t l = 0; l < body_.size(); ++l) target[l] = body_.marker_velocity(l)(c);
    // Past the least number of passes, continue while a pass still changes the velocity at the
    // markers by more than the tolerance. The slip itself is no stopping test: part of it sits in
    // marker patterns the kernels barely see (B D's small eigenvalues), which the passes remove
    // only slowly and which move the grid's velocity (and the force) hardly at all.
    std::vector<double> before;
    for (int pass = 0;; ++pass) {
      const std::vector<double> u = coupling_.interpolate(c, predictor);
      double change = std::numeric_limits<double>::infinity();
      if (pass > 0) {
        change = 0;
        for (std::size_t l = 0; l < u.size(); ++l)
          change = std::max(change, std::abs(u[l] - before[l]));
      }
      if (pass >= forcing_.iterations && (change <= forcing_.pass_tolerance || pass >= most)) {
        for (std::size_t l = 0; l < u.size(); ++l)
          slip_after_forcing_ = std::max(slip_after_forcing_, std::abs(target[l] - u[l]));
        last_change_ = std::max(last_change_, change);
        passes = std::max(passes, pass);
        at_limit = at_limit || change > forcing_.pass_tolerance;
        break;
      }
      before = u;
      for (std::size_t l = 0; l < u.size(); ++l) {
        amount[l] = scale_[c][l] * (target[l] - u[l]);  // dt G_l
        momentum(c) += amount[l] / dt;
        Vec3 unit = Vec3::Zero();
        unit(c) = amount[l] / dt;
        angular += body_.arm(l).cross(unit);
      }
      coupling_.spread(c, amount, predictor);
      coupling_.spread(c, amount, increment_);
    }
    add_forcing(c, increment_);
  }
  passes_ += passes;
  ++steps_;
  if (at_limit && forcing_.pass_tolerance > 0) ++steps_at_limit_;
  // The momentum the forcing gave the fluid is taken from the body; add the change of the
  // momentum of the fluid inside it (at the start of the step).
  Vec3 inside_angular;
  const Vec3 inside = momentum_inside(&inside_angular);
  loads_.force = -momentum;
  loads_.torque = -angular;
  if (have_inside_) {
    loads_.force += (inside - inside_momentum_) / dt;
    loads_.torque += (inside_angular - inside_angular_) / dt;
  }
  inside_momentum_ = inside;
  inside_angular_ = inside_angular;
  have_inside_ = true;
}

// sum over the nodes inside the body of u V (and of r x u V about the centre).
Vec3 DirectForcing::momentum_inside(Vec3* angular) const {
  double local[6] = {0, 0, 0, 0, 0, 0}, all[6];
  const Vec3 reach = body_.shape->half_extent().norm() * Vec3::Ones();
  const flow::IndexRange& o = grid().owned();
  for (int c = 0; c < 3; ++c) {
    // Only the owned nodes within the body's bounding box (its nodes are monotone per direction).
    std::array<int, 3> lo, hi;
    for (int d = 0; d < 3; ++d) {
      lo[d] = o.end[d];
      hi[d] = o.begin[d];
      for (int i = o.begin[d]; i < o.end[d]; ++i)
        if (std::abs(grid().node(c, d, i) - body_.centre(d)) <= reach(d)) {
          lo[d] = std::min(lo[d], i);
          hi[d] = std::max(hi[d], i + 1);
        }
    }
    const flow::OwnedField u(grid().dm(), velocity(c));
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j)
        for (int i = lo[0]; i < hi[0]; ++i) {
          const Vec3 x = grid().position(c, i, j, k);
          if (!body_.contains(x)) continue;
          double volume = 1;
          const int n[3] = {i, j, k};
          for (int d = 0; d < 3; ++d) volume *= grid().control_width(c, d, n[d]);
          Vec3 m = Vec3::Zero();
          m(c) = u(i, j, k) * volume;
          local[c] += m(c);
          const Vec3 r = (x - body_.centre).cross(m);
          for (int d = 0; d < 3; ++d) local[3 + d] += r(d);
        }
  }
  MPI_Allreduce(local, all, 6, MPI_DOUBLE, MPI_SUM, grid().comm());
  *angular = Vec3(all[3], all[4], all[5]);
  return {all[0], all[1], all[2]};
}

double DirectForcing::slip() const {
  double largest = 0;
  for (int c = 0; c < 3; ++c) {
    const std::vector<double> u = coupling_.interpolate(c, velocity(c));
    for (std::size_t l = 0; l < u.size(); ++l)
      largest = std::max(largest, std::abs(body_.marker_velocity(l)(c) - u[l]));
  }
  return largest;
}

void DirectForcing::write_state(Hdf5Writer& h5) const {
  NavierStokes::write_state(h5);
  h5.attribute("ibm_have_inside", have_inside_ ? 1.0 : 0.0);
  for (int k = 0; k < 3; ++k) {
    h5.attribute("ibm_inside_momentum_" + std::to_string(k), inside_momentum_(k));
    h5.attribute("ibm_inside_angular_" + std::to_string(k), inside_angular_(k));
  }
  h5.attribute("ibm_forcing_passes", double(passes_));
  h5.attribute("ibm_forcing_steps", double(steps_));
  h5.attribute("ibm_steps_at_pass_limit", double(steps_at_limit_));
}

void DirectForcing::read_state(const std::filesystem::path& file) {
  NavierStokes::read_state(file);
  have_inside_ = read_hdf5_attribute(file, "ibm_have_inside") != 0;
  for (int k = 0; k < 3; ++k) {
    inside_momentum_(k) = read_hdf5_attribute(file, "ibm_inside_momentum_" + std::to_string(k));
    inside_angular_(k) = read_hdf5_attribute(file, "ibm_inside_angular_" + std::to_string(k));
  }
  // Checkpoints from before the pass counters: the counts start again at the restart.
  passes_ = std::lround(read_hdf5_attribute_or(file, "ibm_forcing_passes", 0));
  steps_ = std::lround(read_hdf5_attribute_or(file, "ibm_forcing_steps", 0));
  steps_at_limit_ = std::lround(read_hdf5_attribute_or(file, "ibm_steps_at_pass_limit", 0));
}

}  // namespace shapeflow::ibm

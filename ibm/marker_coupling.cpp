#include "ibm/marker_coupling.hpp"

#include <mpi.h>

#include <cmath>

#include "flow/field_access.hpp"

namespace shapeflow::ibm {

void MarkerCoupling::locate(int c, const std::vector<Vec3>& markers) {
  markers_ = markers.size();
  auto& entries = entries_[c];
  entries.clear();
  const flow::IndexRange& o = grid_.owned();
  const double reach = kernel_.support();
  struct Hit {
    int index;
    double phi, h;
  };
  std::array<std::vector<Hit>, 3> hits;
  for (std::size_t l = 0; l < markers.size(); ++l) {
    bool empty = false;
    for (int d = 0; d < 3 && !empty; ++d) {
      hits[d].clear();
      const flow::Axis& axis = grid_.axis(d);
      for (int i = o.begin[d]; i < o.end[d]; ++i) {
        const double h = c == d ? grid_.control_width(c, d, i) : axis.width(i);
        double offset = grid_.node(c, d, i) - markers[l](d);
        if (grid_.periodic(d)) offset -= axis.length() * std::round(offset / axis.length());
        const double r = offset / h;
        if (std::abs(r) < reach) hits[d].push_back({i, kernel_(r), h});
      }
      empty = hits[d].empty();
    }
    if (empty) continue;
    for (const Hit& z : hits[2])
      for (const Hit& y : hits[1])
        for (const Hit& x : hits[0]) {
          const double w = x.phi * y.phi * z.phi;
          if (w == 0) continue;
          entries.push_back({int(l), {x.index, y.index, z.index}, w, 1.0 / (x.h * y.h * z.h)});
        }
  }
}

std::vector<double> MarkerCoupling::interpolate(int c, Vec field) const {
  std::vector<double> local(markers_, 0.0), all(markers_, 0.0);
  {
    const flow::OwnedField u(grid_.dm(), field);
    for (const Entry& e : entries_[c])
      local[e.marker] += e.weight * u(e.node[0], e.node[1], e.node[2]);
  }
  MPI_Allreduce(local.data(), all.data(), int(markers_), MPI_DOUBLE, MPI_SUM, grid_.comm());
  return all;
}

void MarkerCoupling::spread(int c, const std::vector<double>& amount, Vec field) const {
  flow::OwnedField f(grid_.dm(), field);
  for (const Entry& e : entries_[c]) {
    if (grid_.boundary_face(c, e.node[c])) continue;
    f(e.node[0], e.node[1], e.node[2]) += amount[e.marker] * e.weight * e.inverse_volume;
  }
}

std::vector<double> MarkerCoupling::overlap(int c) const {
  // c(x) on the owned nodes (a map from node to density), then interpolated back.
  std::vector<double> local(markers_, 0.0), all(markers_, 0.0);
  const flow::IndexRange& o = grid_.owned();
  const int nx = o.size(0), ny = o.size(1);
  auto flat = [&](const std::array<int, 3>& n) {
    return std::size_t(((n[2] - o.begin[2]) * ny + (n[1] - o.begin[1])) * nx + (n[0] - o.begin[0]));
  };
  std::vector<double> density(std::size_t(nx) * ny * o.size(2), 0.0);
  for (const Entry& e : entries_[c]) density[flat(e.node)] += e.weight * e.inverse_volume;
  for (const Entry& e : entries_[c]) local[e.marker] += e.weight * density[flat(e.node)];
  MPI_Allreduce(local.data(), all.data(), int(markers_), MPI_DOUBLE, MPI_SUM, grid_.comm());
  return all;
}

double MarkerCoupling::forcing_spectral_radius(int c, const std::vector<double>& scale,
                                               int iterations) const {
  PetscVecHandle scratch;
  PETSC_CHECK(DMCreateGlobalVector(grid_.dm(), scratch.out()));
  std::vector<double> v(markers_), amount(markers_);
  for (std::size_t l = 0; l < markers_; ++l) v[l] = 1.0 + 0.5 * std::sin(3.0 * l);  // generic
  double radius = 0;
  // On the symmetric D^1/2 B D^1/2, which has the eigenvalues of B D: the norm ratio then
  // converges to the spectral radius from below.
  for (int it = 0; it < iterations; ++it) {
    double norm = 0;
    for (double x : v) norm += x * x;
    norm = std::sqrt(norm);
    for (std::size_t l = 0; l < markers_; ++l) amount[l] = std::sqrt(scale[l]) * v[l] / norm;
    PETSC_CHECK(VecSet(scratch, 0.0));
    spread(c, amount, scratch);
    v = interpolate(c, scratch);
    double next = 0;
    for (std::size_t l = 0; l < markers_; ++l) {
      v[l] *= std::sqrt(scale[l]);
      next += v[l] * v[l];
    }
    radius = std::sqrt(next);
  }
  return radius;
}

}  // namespace shapeflow::ibm

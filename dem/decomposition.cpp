#include "dem/decomposition.hpp"

#include <fmt/format.h>
#include <petscdmda.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/runtime/petsc_handles.hpp"

namespace shapeflow::dem {

Decomposition::Decomposition(const Domain& domain) : domain_(domain) {
  for (int k = 0; k < 3; ++k) cuts_[k] = {domain.lower(k), domain.upper(k)};
}

Decomposition::Decomposition(MPI_Comm comm, const Domain& domain,
                             std::array<std::vector<double>, 3> cuts)
    : comm_(comm), domain_(domain), cuts_(std::move(cuts)) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  for (int k = 0; k < 3; ++k) {
    const auto& c = cuts_[k];
    if (c.size() < 2 || !std::is_sorted(c.begin(), c.end()) ||
        std::adjacent_find(c.begin(), c.end()) != c.end())
      throw Error(
          fmt::format("domain decomposition: the cuts along axis {} are not increasing", k));
    if (std::abs(c.front() - domain.lower(k)) > 1e-12 * domain.length()(k) ||
        std::abs(c.back() - domain.upper(k)) > 1e-12 * domain.length()(k))
      throw Error(
          fmt::format("domain decomposition: the cuts along axis {} do not span the box", k));
    cuts_[k].front() = domain.lower(k);
    cuts_[k].back() = domain.upper(k);
    dims_[k] = int(c.size()) - 1;
  }
  if (dims_[0] * dims_[1] * dims_[2] != size_)
    throw Error(fmt::format("domain decomposition: {} x {} x {} boxes for {} ranks", dims_[0],
                            dims_[1], dims_[2], size_));
  coords_ = {rank_ % dims_[0], (rank_ / dims_[0]) % dims_[1], rank_ / (dims_[0] * dims_[1])};
}

Decomposition Decomposition::from_dmda(MPI_Comm comm, DM da, const Domain& domain,
                                       const std::array<std::vector<double>, 3>& faces) {
  PetscInt cells[3], m, n, p;
  PETSC_CHECK(DMDAGetInfo(da, nullptr, &cells[0], &cells[1], &cells[2], &m, &n, &p, nullptr,
                          nullptr, nullptr, nullptr, nullptr, nullptr));
  const PetscInt *lx, *ly, *lz;
  PETSC_CHECK(DMDAGetOwnershipRanges(da, &lx, &ly, &lz));
  const PetscInt counts[3] = {m, n, p};
  const PetscInt* ranges[3] = {lx, ly, lz};
  std::array<std::vector<double>, 3> cuts;
  for (int k = 0; k < 3; ++k) {
    if (faces[k].size() != std::size_t(cells[k]) + 1)
      throw Error(
          fmt::format("domain decomposition: {} face coordinates along axis {} for {} cells",
                      faces[k].size(), k, cells[k]));
    PetscInt first = 0;
    cuts[k].push_back(faces[k].front());
    for (PetscInt r = 0; r < counts[k]; ++r) {
      first += ranges[k][r];
      cuts[k].push_back(faces[k][std::size_t(first)]);
    }
  }
  return Decomposition(comm, domain, cuts);
}

Decomposition Decomposition::from_petsc(MPI_Comm comm, const Domain& domain,
                                        const std::array<int, 3>& cells,
                                        const std::array<int, 3>& layout) {
  auto ranks = [&](int k) { return layout[k] > 0 ? PetscInt(layout[k]) : PetscInt(PETSC_DECIDE); };
  DM da = nullptr;
  PETSC_CHECK(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                           DMDA_STENCIL_BOX, cells[0], cells[1], cells[2], ranks(0), ranks(1),
                           ranks(2), 1, 0, nullptr, nullptr, nullptr, &da));
  PetscDmHandle handle(da);
  PETSC_CHECK(DMSetUp(da));
  std::array<std::vector<double>, 3> faces;
  for (int k = 0; k < 3; ++k) {
    const double h = domain.length()(k) / cells[k];
    for (int i = 0; i <= cells[k]; ++i)
      faces[k].push_back(i == cells[k] ? domain.upper(k) : domain.lower(k) + i * h);
  }
  return from_dmda(comm, da, domain, faces);
}

Decomposition Decomposition::with_min_width(MPI_Comm comm, const Domain& domain, double min_width,
                                            const std::array<int, 3>& layout) {
  int size;
  MPI_Comm_size(comm, &size);
  if (size == 1) return Decomposition(domain);
  std::array<int, 3> cells;
  long total = 1;
  for (int k = 0; k < 3; ++k) {
    cells[k] = std::max(1, int(std::floor(domain.length()(k) / min_width)));
    total *= cells[k];
  }
  bool fits = total >= size;
  for (int k = 0; k < 3; ++k) fits &= layout[k] <= cells[k];
  if (!fits)
    throw InputError(fmt::format(
        "the box ({:.4g} x {:.4g} x {:.4g} m) is too small for {} ranks{}: each rank's part must "
        "be at least {:.4g} m wide (twice the largest particle's bounding radius plus the skin)",
        domain.length().x(), domain.length().y(), domain.length().z(), size,
        layout[0] * layout[1] * layout[2] > 0
            ? fmt::format(" as {} x {} x {}", layout[0], layout[1], layout[2])
            : std::string(),
        min_width));
  return from_petsc(comm, domain, cells, layout);
}

double Decomposition::narrowest() const {
  double width = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (split(k))
      for (int i = 0; i < dims_[k]; ++i) width = std::min(width, cuts_[k][i + 1] - cuts_[k][i]);
  return width;
}

int Decomposition::slab(int axis, double x) const {
  const auto& c = cuts_[axis];
  const int i = int(std::upper_bound(c.begin() + 1, c.end() - 1, x) - (c.begin() + 1));
  return std::clamp(i, 0, dims_[axis] - 1);
}

int Decomposition::rank_of(const Vec3& x) const {
  if (size_ == 1) return 0;
  const Vec3 wrapped = domain_.wrap(x);
  return rank_at({slab(0, wrapped.x()), slab(1, wrapped.y()), slab(2, wrapped.z())});
}

int Decomposition::neighbour(int axis, int side) const {
  std::array<int, 3> c = coords_;
  c[axis] += side;
  if (c[axis] < 0 || c[axis] >= dims_[axis]) {
    if (!domain_.periodic[axis]) return -1;
    c[axis] = (c[axis] + dims_[axis]) % dims_[axis];
  }
  return rank_at(c);
}

double Decomposition::periodic_shift(int axis, int side) const {
  if (side < 0 && coords_[axis] == 0) return domain_.length()(axis);
  if (side > 0 && coords_[axis] == dims_[axis] - 1) return -domain_.length()(axis);
  return 0;
}

Domain Decomposition::search_domain(double halo) const {
  Domain d = domain_;
  for (int k = 0; k < 3; ++k)
    if (split(k)) {
      d.lower(k) = lower(k) - halo;
      d.upper(k) = upper(k) + halo;
      d.periodic[k] = false;
    }
  return d;
}

}  // namespace shapeflow::dem

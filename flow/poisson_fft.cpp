#include "flow/poisson_fft.hpp"

#include <fftw3.h>
#include <petscao.h>
#include <petscdmda.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/math.hpp"
#include "flow/laplacian.hpp"

namespace shapeflow::flow {

namespace {
bool periodic_and_uniform(const StaggeredGrid& grid, int d) {
  return grid.periodic(d) && grid.axis(d).largest_growth() < 1 + 1e-9;
}

// [begin, end) of rank r's share of n items over size ranks, as even as can be.
std::array<int, 2> share(int n, int r, int size) {
  const int base = n / size, extra = n % size;
  const int begin = r * base + std::min(r, extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

// The eigenvalues of the periodic second difference (1/h^2)(2 phi_i - phi_i-1 - phi_i+1), per
// half-complex index i (frequency min(i, n - i)).
std::vector<double> periodic_eigenvalues(int n, double h) {
  std::vector<double> e(n);
  for (int i = 0; i < n; ++i) {
    const double s = std::sin(pi * std::min(i, n - i) / n);
    e[i] = 4 / (h * h) * s * s;
  }
  return e;
}
}  // namespace

int FftPoisson::line_direction(const StaggeredGrid& grid) {
  int line = -1, periodic = 0;
  for (int d = 0; d < 3; ++d) {
    if (periodic_and_uniform(grid, d))
      ++periodic;
    else
      line = d;
  }
  // The line direction must not be periodic itself: its systems are then plain tridiagonal.
  return periodic == 2 && !grid.periodic(line) ? line : -1;
}

FftPoisson::FftPoisson(const StaggeredGrid& grid) : grid_(grid) {
  q_ = line_direction(grid);
  if (q_ < 0)
    throw Error(
        "the FFT pressure solver needs two periodic, uniform directions and a third one "
        "that is not periodic");
  p1_ = q_ == 0 ? 1 : 0;
  p2_ = q_ == 2 ? 1 : 2;
  nq_ = grid.cells(q_);
  n1_ = grid.cells(p1_);
  n2_ = grid.cells(p2_);
  int rank, size;
  MPI_Comm_rank(grid.comm(), &rank);
  MPI_Comm_size(grid.comm(), &size);
  q_range_ = share(nq_, rank, size);
  p2_range_ = share(n2_, rank, size);
  const PetscInt total = PetscInt(nq_) * n1_ * n2_;
  const PetscInt plane_count = PetscInt(q_range_[1] - q_range_[0]) * n1_ * n2_;
  const PetscInt line_count = PetscInt(p2_range_[1] - p2_range_[0]) * n1_ * nq_;
  PETSC_CHECK(VecCreateMPI(grid.comm(), plane_count, total, planes_.out()));
  PETSC_CHECK(VecCreateMPI(grid.comm(), line_count, total, lines_.out()));

  // Grid -> planes: entry (q, p2, p1) of the planes layout is the cell with those indices, whose
  // PETSc index in the grid's vectors the DMDA's application ordering gives.
  std::array<PetscInt, 3> n{PetscInt(grid.cells(0)), PetscInt(grid.cells(1)),
                            PetscInt(grid.cells(2))};
  std::vector<PetscInt> from;
  from.reserve(plane_count);
  for (int q = q_range_[0]; q < q_range_[1]; ++q)
    for (int b = 0; b < n2_; ++b)
      for (int a = 0; a < n1_; ++a) {
        std::array<PetscInt, 3> idx{};
        idx[q_] = q;
        idx[p1_] = a;
        idx[p2_] = b;
        from.push_back(idx[0] + n[0] * (idx[1] + n[1] * idx[2]));  // the natural ordering
      }
  AO ao;
  PETSC_CHECK(DMDAGetAO(grid.dm(), &ao));
  PETSC_CHECK(AOApplicationToPetsc(ao, PetscInt(from.size()), from.data()));
  PetscInt plane_start;
  PETSC_CHECK(VecGetOwnershipRange(planes_, &plane_start, nullptr));
  IS is_from, is_to;
  PETSC_CHECK(ISCreateGeneral(grid.comm(), PetscInt(from.size()), from.data(), PETSC_COPY_VALUES,
                              &is_from));
  PETSC_CHECK(ISCreateStride(grid.comm(), plane_count, plane_start, 1, &is_to));
  Vec template_vector;
  PETSC_CHECK(DMGetGlobalVector(grid.dm(), &template_vector));
  PETSC_CHECK(VecScatterCreate(template_vector, is_from, planes_, is_to, &grid_to_planes_));
  PETSC_CHECK(DMRestoreGlobalVector(grid.dm(), &template_vector));
  PETSC_CHECK(ISDestroy(&is_from));
  PETSC_CHECK(ISDestroy(&is_to));

  // Planes -> lines: entry (p2, p1, q) of the lines layout; the planes layout is contiguous in
  // q-major order over the ranks, so its global index is ((q n2) + p2) n1 + p1.
  from.clear();
  for (int b = p2_range_[0]; b < p2_range_[1]; ++b)
    for (int a = 0; a < n1_; ++a)
      for (int q = 0; q < nq_; ++q) from.push_back((PetscInt(q) * n2_ + b) * n1_ + a);
  PetscInt line_start;
  PETSC_CHECK(VecGetOwnershipRange(lines_, &line_start, nullptr));
  PETSC_CHECK(ISCreateGeneral(grid.comm(), PetscInt(from.size()), from.data(), PETSC_COPY_VALUES,
                              &is_from));
  PETSC_CHECK(ISCreateStride(grid.comm(), line_count, line_start, 1, &is_to));
  PETSC_CHECK(VecScatterCreate(planes_, is_from, lines_, is_to, &planes_to_lines_));
  PETSC_CHECK(ISDestroy(&is_from));
  PETSC_CHECK(ISDestroy(&is_to));

  // The operator per unit volume from the assembled rows: along p1 and p2 the periodic second
  // difference (checked), along q the tridiagonal rows.
  const double h1 = grid.axis(p1_).width(0), h2 = grid.axis(p2_).width(0);
  eigen1_ = periodic_eigenvalues(n1_, h1);
  eigen2_ = periodic_eigenvalues(n2_, h2);
  for (int q = 0; q < nq_; ++q) {
    std::array<int, 3> idx{0, 0, 0};
    idx[q_] = q;
    const StencilRow row = laplacian_row(grid, pressure, idx);
    double lower = 0, upper = 0;
    for (int e = 0; e < row.size; ++e) {
      const StencilEntry& entry = row.entries[e];
      const double per_volume = entry.weight / row.volume;
      if (entry.offset[q_] == -1) lower = per_volume;
      if (entry.offset[q_] == 1) upper = per_volume;
      for (auto [d, h] : {std::pair{p1_, h1}, std::pair{p2_, h2}})
        if (entry.offset[d] != 0 && std::abs(per_volume * h * h - 1) > 1e-9)
          throw Error(
              "the FFT pressure solver: the Laplacian along a periodic direction is not "
              "the uniform second difference");
    }
    lower_.push_back(lower);
    upper_.push_back(upper);
    volume_.push_back(row.volume);
  }

  // Real half-complex transforms of every local plane (n2 x n1, p1 fastest). FFTW_ESTIMATE:
  // the same algorithm on every run, hence the same rounding (restarts are bit for bit).
  const int planes = q_range_[1] - q_range_[0];
  if (planes > 0) {
    std::vector<double> buffer(std::size_t(planes) * n1_ * n2_);
    const int dims[2] = {n2_, n1_};
    const fftw_r2r_kind forward[2] = {FFTW_R2HC, FFTW_R2HC}, backward[2] = {FFTW_HC2R, FFTW_HC2R};
    const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    plan_forward_ = fftw_plan_many_r2r(2, dims, planes, buffer.data(), nullptr, 1, n1_ * n2_,
                                       buffer.data(), nullptr, 1, n1_ * n2_, forward, flags);
    plan_backward_ = fftw_plan_many_r2r(2, dims, planes, buffer.data(), nullptr, 1, n1_ * n2_,
                                        buffer.data(), nullptr, 1, n1_ * n2_, backward, flags);
    if (!plan_forward_ || !plan_backward_) throw Error("FFTW could not plan the transforms");
  }
}

FftPoisson::~FftPoisson() {
  if (plan_forward_) fftw_destroy_plan(static_cast<fftw_plan>(plan_forward_));
  if (plan_backward_) fftw_destroy_plan(static_cast<fftw_plan>(plan_backward_));
  if (grid_to_planes_) VecScatterDestroy(&grid_to_planes_);
  if (planes_to_lines_) VecScatterDestroy(&planes_to_lines_);
}

void FftPoisson::solve(Vec b, Vec phi) {
  PETSC_CHECK(VecScatterBegin(grid_to_planes_, b, planes_, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterEnd(grid_to_planes_, b, planes_, INSERT_VALUES, SCATTER_FORWARD));
  {
    PetscScalar* data;
    PETSC_CHECK(VecGetArray(planes_, &data));
    const std::size_t plane = std::size_t(n1_) * n2_;
    for (int q = q_range_[0]; q < q_range_[1]; ++q)  // per unit volume
      for (std::size_t k = 0; k < plane; ++k) data[(q - q_range_[0]) * plane + k] /= volume_[q];
    if (plan_forward_) fftw_execute_r2r(static_cast<fftw_plan>(plan_forward_), data, data);
    PETSC_CHECK(VecRestoreArray(planes_, &data));
  }
  PETSC_CHECK(VecScatterBegin(planes_to_lines_, planes_, lines_, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterEnd(planes_to_lines_, planes_, lines_, INSERT_VALUES, SCATTER_FORWARD));
  {
    PetscScalar* data;
    PETSC_CHECK(VecGetArray(lines_, &data));
    std::vector<double> c(nq_), d(nq_);  // the Thomas algorithm's modified coefficients
    for (int b2 = p2_range_[0]; b2 < p2_range_[1]; ++b2)
      for (int a = 0; a < n1_; ++a) {
        double* f = data + (std::size_t(b2 - p2_range_[0]) * n1_ + a) * nq_;
        const double lambda = eigen1_[a] + eigen2_[b2];
        // -lower phi_j-1 + (lower + upper + lambda) phi_j - upper phi_j+1 = f_j; for the mean
        // mode (lambda = 0, singular) phi_0 = 0 instead of the first row, which holds anyway
        // as the right-hand side sums to zero.
        const bool singular = a == 0 && b2 == 0;
        double diagonal = singular ? 1 : lower_[0] + upper_[0] + lambda;
        c[0] = singular ? 0 : -upper_[0] / diagonal;
        d[0] = singular ? 0 : f[0] / diagonal;
        for (int j = 1; j < nq_; ++j) {
          diagonal = lower_[j] + upper_[j] + lambda + lower_[j] * c[j - 1];
          c[j] = -upper_[j] / diagonal;
          d[j] = (f[j] + lower_[j] * d[j - 1]) / diagonal;
        }
        f[nq_ - 1] = d[nq_ - 1];
        for (int j = nq_ - 2; j >= 0; --j) f[j] = d[j] - c[j] * f[j + 1];
      }
    PETSC_CHECK(VecRestoreArray(lines_, &data));
  }
  PETSC_CHECK(VecScatterBegin(planes_to_lines_, lines_, planes_, INSERT_VALUES, SCATTER_REVERSE));
  PETSC_CHECK(VecScatterEnd(planes_to_lines_, lines_, planes_, INSERT_VALUES, SCATTER_REVERSE));
  {
    PetscScalar* data;
    PETSC_CHECK(VecGetArray(planes_, &data));
    if (plan_backward_) fftw_execute_r2r(static_cast<fftw_plan>(plan_backward_), data, data);
    PetscInt local;
    PETSC_CHECK(VecGetLocalSize(planes_, &local));
    const double scale = 1.0 / (double(n1_) * n2_);  // FFTW's transforms are unnormalised
    for (PetscInt k = 0; k < local; ++k) data[k] *= scale;
    PETSC_CHECK(VecRestoreArray(planes_, &data));
  }
  PETSC_CHECK(VecScatterBegin(grid_to_planes_, planes_, phi, INSERT_VALUES, SCATTER_REVERSE));
  PETSC_CHECK(VecScatterEnd(grid_to_planes_, planes_, phi, INSERT_VALUES, SCATTER_REVERSE));
  PetscScalar sum;
  PETSC_CHECK(VecSum(phi, &sum));
  PETSC_CHECK(VecShift(phi, -sum / (double(nq_) * n1_ * n2_)));
}

}  // namespace shapeflow::flow

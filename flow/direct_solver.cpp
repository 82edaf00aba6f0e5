#include "flow/direct_solver.hpp"

#include <fftw3.h>
#include <petscao.h>
#include <petscdmda.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/math.hpp"
#include "flow/grid_loops.hpp"
#include "flow/laplacian.hpp"

namespace shapeflow::flow {

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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

// The cost of the dense transforms with lines along q: the sizes of the other directions that
// are not periodic and uniform.
int dense_modes(const StaggeredGrid& grid, int q) {
  int modes = 0;
  for (int d = 0; d < 3; ++d)
    if (d != q && !periodic_and_uniform(grid, d)) modes += grid.cells(d);
  return modes;
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-10 * std::max(std::abs(a), std::abs(b));
}
}  // namespace

// -L per unit volume along d, read from the rows through a reference unknown (the first, or the
// first after a prescribed boundary face) with its index along d varied.
DirectSolver::Tridiagonal DirectSolver::per_volume_operator(int d) const {
  std::array<int, 3> reference{0, 0, 0};
  if (component_ < 3 && grid_.boundary_face(component_, 0) && grid_.cells(component_) > 1)
    reference[component_] = 1;
  Tridiagonal t;
  for (int i = 0; i < grid_.cells(d); ++i) {
    std::array<int, 3> idx = reference;
    idx[d] = i;
    const StencilRow row = laplacian_row(grid_, component_, idx);
    double lower = 0, upper = 0;
    for (int e = 0; e < row.size; ++e) {
      const StencilEntry& entry = row.entries[e];
      if (entry.known) continue;  // a prescribed value: the right-hand side's
      if (entry.offset[d] == -1) lower = -entry.weight / row.volume;
      if (entry.offset[d] == 1) upper = -entry.weight / row.volume;
    }
    t.lower.push_back(lower);
    t.diagonal.push_back(-row.centre_along[d] / row.volume);
    t.upper.push_back(upper);
  }
  return t;
}

int DirectSolver::line_direction(const StaggeredGrid& grid, int component, int max_dense_modes) {
  int best = -1;
  if (component < 3 && !grid.periodic(component)) {
    best = component;  // its boundary faces must be rows of the lines
  } else {
    for (int q = 0; q < 3; ++q) {
      if (grid.periodic(q)) continue;  // the lines' systems are plain tridiagonal
      if (best < 0 || dense_modes(grid, q) < dense_modes(grid, best) ||
          (dense_modes(grid, q) == dense_modes(grid, best) && grid.cells(q) > grid.cells(best)))
        best = q;
    }
  }
  if (best >= 0 && max_dense_modes >= 0 && dense_modes(grid, best) > max_dense_modes) return -1;
  return best;
}

bool DirectSolver::prescribed(int j) const {
  return component_ < 3 && q_ == component_ && grid_.boundary_face(component_, j);
}

DirectSolver::DirectSolver(const StaggeredGrid& grid, int component, double shift, double scale)
    : grid_(grid), component_(component), shift_(shift), scale_(scale) {
  if (shift < 0 || scale <= 0 || (shift == 0 && component != pressure))
    throw Error("the direct solver: expected shift >= 0 and scale > 0 (shift 0: the pressure)");
  q_ = line_direction(grid, component);
  if (q_ < 0) throw Error("the direct solver needs a direction that is not periodic");
  const int p1 = q_ == 0 ? 1 : 0, p2 = q_ == 2 ? 1 : 2;
  nq_ = grid.cells(q_);
  const int n1 = grid.cells(p1), n2 = grid.cells(p2);
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < grid.cells(d); ++i)
      widths_[d].push_back(grid.control_width(component, d, i));
  int rank, size;
  MPI_Comm_rank(grid.comm(), &rank);
  MPI_Comm_size(grid.comm(), &size);
  q_range_ = share(nq_, rank, size);
  p2_range_ = share(n2, rank, size);
  const PetscInt total = PetscInt(nq_) * n1 * n2;
  const PetscInt plane_count = PetscInt(q_range_[1] - q_range_[0]) * n1 * n2;
  const PetscInt line_count = PetscInt(p2_range_[1] - p2_range_[0]) * n1 * nq_;
  PETSC_CHECK(VecCreateMPI(grid.comm(), plane_count, total, planes_.out()));
  PETSC_CHECK(VecCreateMPI(grid.comm(), line_count, total, lines_.out()));

  // Grid -> planes: entry (q, p2, p1) of the planes layout is the cell with those indices, whose
  // PETSc index in the grid's vectors the DMDA's application ordering gives.
  std::array<PetscInt, 3> n{PetscInt(grid.cells(0)), PetscInt(grid.cells(1)),
                            PetscInt(grid.cells(2))};
  std::vector<PetscInt> from;
  from.reserve(plane_count);
  for (int q = q_range_[0]; q < q_range_[1]; ++q)
    for (int b = 0; b < n2; ++b)
      for (int a = 0; a < n1; ++a) {
        std::array<PetscInt, 3> idx{};
        idx[q_] = q;
        idx[p1] = a;
        idx[p2] = b;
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
    for (int a = 0; a < n1; ++a)
      for (int q = 0; q < nq_; ++q) from.push_back((PetscInt(q) * n2 + b) * n1 + a);
  PetscInt line_start;
  PETSC_CHECK(VecGetOwnershipRange(lines_, &line_start, nullptr));
  PETSC_CHECK(ISCreateGeneral(grid.comm(), PetscInt(from.size()), from.data(), PETSC_COPY_VALUES,
                              &is_from));
  PETSC_CHECK(ISCreateStride(grid.comm(), line_count, line_start, 1, &is_to));
  PETSC_CHECK(VecScatterCreate(planes_, is_from, lines_, is_to, &planes_to_lines_));
  PETSC_CHECK(ISDestroy(&is_from));
  PETSC_CHECK(ISDestroy(&is_to));

  for (int d = 0; d < 3; ++d) tables_[d] = per_volume_operator(d);
  // Row j of every line: lower x_j-1 + (diagonal + modes lambda) x_j + upper x_j+1 = f_j, lambda
  // the pair of modes' eigenvalue; a prescribed boundary face's row is its shift alone.
  const Tridiagonal& t = tables_[q_];
  for (int j = 0; j < nq_; ++j) {
    const bool fixed = prescribed(j);
    line_rows_.lower.push_back(fixed ? 0 : scale_ * t.lower[j]);
    line_rows_.diagonal.push_back(fixed ? shift_ : shift_ + scale_ * t.diagonal[j]);
    line_rows_.modes.push_back(fixed ? 0 : scale_);
    line_rows_.upper.push_back(fixed ? 0 : scale_ * t.upper[j]);
  }
  const int planes = q_range_[1] - q_range_[0];
  build_modes(m1_, p1, true, planes);
  build_modes(m2_, p2, false, planes);
  check_separable();
}

// The modes of the operator along `direction`. FFTW_ESTIMATE plans: the same algorithm on every
// run, hence the same rounding (restarts are bit for bit).
void DirectSolver::build_modes(Modes& m, int direction, bool fastest, int planes) {
  m.direction = direction;
  m.n = grid_.cells(direction);
  m.fft = periodic_and_uniform(grid_, direction);
  const int n1 = grid_.cells(q_ == 0 ? 1 : 0), n2 = grid_.cells(q_ == 2 ? 1 : 2);
  if (m.fft) {
    const double h = grid_.axis(direction).width(0);
    const Tridiagonal& t = tables_[direction];
    for (int i = 0; i < m.n; ++i)  // the eigenvalues below are those of this operator
      if (!close(t.lower[i] * h * h, -1) || !close(t.upper[i] * h * h, -1) ||
          !close(t.diagonal[i] * h * h, 2))
        throw Error("the direct solver: the Laplacian along periodic direction " +
                    std::to_string(direction) + " is not the uniform second difference");
    m.eigenvalues = periodic_eigenvalues(m.n, h);
    m.scale = 1.0 / m.n;
    if (planes == 0) return;
    std::vector<double> buffer(std::size_t(planes) * n1 * n2);
    const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    // Along p1 the lines of a plane are contiguous; along p2 they are strided by n1.
    const fftw_iodim line{m.n, fastest ? 1 : n1, fastest ? 1 : n1};
    const fftw_iodim loops[2] = {
        {planes * (fastest ? n2 : 1), fastest ? n1 : n1 * n2, fastest ? n1 : n1 * n2},
        {fastest ? 1 : n1, 1, 1}};
    const fftw_r2r_kind forward = FFTW_R2HC, backward = FFTW_HC2R;
    m.plan_forward =
        fftw_plan_guru_r2r(1, &line, 2, loops, buffer.data(), buffer.data(), &forward, flags);
    m.plan_backward =
        fftw_plan_guru_r2r(1, &line, 2, loops, buffer.data(), buffer.data(), &backward, flags);
    if (!m.plan_forward || !m.plan_backward) throw Error("FFTW could not plan the transforms");
    return;
  }
  // T, -L per unit volume along the direction, with its wrap when periodic. A diagonal
  // similarity S T S^-1 makes it symmetric: S = W^1/2 (W the widths) where the fluxes are
  // symmetric; a wall's one-sided closure (flow/laplacian.hpp) is not, and the chain
  // s_i+1 / s_i = (T_i,i+1 / T_i+1,i)^1/2 is the similarity of any tridiagonal T whose
  // neighbouring weights have one sign.
  const Tridiagonal& t = tables_[direction];
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m.n, m.n);
  for (int i = 0; i < m.n; ++i) {
    a(i, (i - 1 + m.n) % m.n) += t.lower[i];
    a(i, (i + 1) % m.n) += t.upper[i];
    a(i, i) += t.diagonal[i];
  }
  Eigen::ArrayXd similarity(m.n);
  if (grid_.periodic(direction)) {
    similarity = Eigen::Map<const Eigen::ArrayXd>(widths_[direction].data(), m.n).sqrt();
  } else {
    similarity[0] = 1;
    for (int i = 0; i + 1 < m.n; ++i) {
      if (!(t.upper[i] < 0 && t.lower[i + 1] < 0))
        throw Error("the direct solver: the operator along direction " + std::to_string(direction) +
                    " does not couple neighbours");
      similarity[i + 1] = similarity[i] * std::sqrt(t.upper[i] / t.lower[i + 1]);
    }
  }
  Eigen::MatrixXd symmetric =
      similarity.matrix().asDiagonal() * a * similarity.inverse().matrix().asDiagonal();
  if ((symmetric - symmetric.transpose()).cwiseAbs().maxCoeff() >
      1e-10 * symmetric.cwiseAbs().maxCoeff())
    throw Error("the direct solver: the Laplacian along direction " + std::to_string(direction) +
                " is not symmetric under a diagonal similarity");
  symmetric = 0.5 * (symmetric + symmetric.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric);
  if (eigen.info() != Eigen::Success)
    throw Error("the direct solver: no eigenbasis along direction " + std::to_string(direction));
  Eigen::MatrixXd basis = eigen.eigenvectors();
  m.eigenvalues.assign(eigen.eigenvalues().data(), eigen.eigenvalues().data() + m.n);
  if (shift_ == 0) {
    // No side fixes the pressure: the constants are the first mode, exactly (the mean's line is
    // then singular, as with the FFTs' zero frequency).
    if (std::abs(m.eigenvalues[0]) > 1e-9 * std::max(1.0, std::abs(m.eigenvalues.back())))
      throw Error("the direct solver: the pressure operator along direction " +
                  std::to_string(direction) + " has no constant mode");
    m.eigenvalues[0] = 0;
    basis.col(0) = similarity.matrix() / similarity.matrix().norm();
  }
  m.forward = basis.transpose() * similarity.matrix().asDiagonal();  // Q^T S
  m.backward = similarity.inverse().matrix().asDiagonal() * basis;   // S^-1 Q
}

// Every owned row of the Laplacian, per unit volume, must be the sum of the three directions'
// tables (a boundary face's row is its volume alone): what the solver diagonalises is then the
// assembled matrix.
void DirectSolver::check_separable() const {
  for_owned(grid_, [&](const std::array<int, 3>& n) {
    const StencilRow row = laplacian_row(grid_, component_, n);
    double volume = 1;
    for (int d = 0; d < 3; ++d) volume *= widths_[d][n[d]];
    bool separable = close(row.volume, volume);
    if (!(component_ < 3 && grid_.boundary_face(component_, n[component_]))) {
      std::array<double, 3> lower{}, upper{};
      for (int e = 0; e < row.size; ++e) {
        const StencilEntry& entry = row.entries[e];
        for (int d = 0; d < 3; ++d)
          if (!entry.known && entry.offset[d] != 0)
            (entry.offset[d] < 0 ? lower : upper)[d] = -entry.weight / row.volume;
      }
      for (int d = 0; d < 3; ++d) {
        const Tridiagonal& t = tables_[d];
        separable &= close(lower[d], t.lower[n[d]]) && close(upper[d], t.upper[n[d]]) &&
                     close(-row.centre_along[d] / row.volume, t.diagonal[n[d]]);
      }
    }
    if (!separable)
      throw Error("the direct solver: the Laplacian row of unknown (" + std::to_string(n[0]) +
                  ", " + std::to_string(n[1]) + ", " + std::to_string(n[2]) + ") of component " +
                  std::to_string(component_) + " is not separable");
  });
}

DirectSolver::~DirectSolver() {
  for (Modes* m : {&m1_, &m2_}) {
    if (m->plan_forward) fftw_destroy_plan(static_cast<fftw_plan>(m->plan_forward));
    if (m->plan_backward) fftw_destroy_plan(static_cast<fftw_plan>(m->plan_backward));
  }
  if (grid_to_planes_) VecScatterDestroy(&grid_to_planes_);
  if (planes_to_lines_) VecScatterDestroy(&planes_to_lines_);
}

// The local planes (q, p2, p1; p1 fastest) to their modal coefficients and back.
void DirectSolver::transform(double* data, bool forward) {
  const int planes = q_range_[1] - q_range_[0];
  if (planes == 0) return;
  const int n1 = m1_.n, n2 = m2_.n;
  buffer_.resize(std::size_t(planes) * n1 * n2);
  for (Modes* m : {&m1_, &m2_}) {
    if (m->fft) {
      fftw_execute_r2r(static_cast<fftw_plan>(forward ? m->plan_forward : m->plan_backward), data,
                       data);
      continue;
    }
    const Eigen::MatrixXd& matrix = forward ? m->forward : m->backward;
    if (m == &m1_) {  // p1: every row of every plane, X <- X M^T
      Eigen::Map<RowMajor> x(data, std::ptrdiff_t(planes) * n2, n1);
      Eigen::Map<RowMajor> y(buffer_.data(), std::ptrdiff_t(planes) * n2, n1);
      y.noalias() = x * matrix.transpose();
      x = y;
    } else {  // every plane: X <- M X
      for (int p = 0; p < planes; ++p) {
        Eigen::Map<RowMajor> x(data + std::size_t(p) * n1 * n2, n2, n1);
        Eigen::Map<RowMajor> y(buffer_.data(), n2, n1);
        y.noalias() = matrix * x;
        x = y;
      }
    }
  }
}

void DirectSolver::solve(Vec b, Vec x) {
  const int p1 = m1_.direction, p2 = m2_.direction, n1 = m1_.n, n2 = m2_.n;
  PETSC_CHECK(VecScatterBegin(grid_to_planes_, b, planes_, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterEnd(grid_to_planes_, b, planes_, INSERT_VALUES, SCATTER_FORWARD));
  {
    PetscScalar* data;
    PETSC_CHECK(VecGetArray(planes_, &data));
    std::size_t k = 0;
    for (int q = q_range_[0]; q < q_range_[1]; ++q)  // per unit volume
      for (int b2 = 0; b2 < n2; ++b2)
        for (int a = 0; a < n1; ++a) data[k++] /= widths_[q_][q] * widths_[p2][b2] * widths_[p1][a];
    transform(data, true);
    PETSC_CHECK(VecRestoreArray(planes_, &data));
  }
  PETSC_CHECK(VecScatterBegin(planes_to_lines_, planes_, lines_, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterEnd(planes_to_lines_, planes_, lines_, INSERT_VALUES, SCATTER_FORWARD));
  {
    PetscScalar* data;
    PETSC_CHECK(VecGetArray(lines_, &data));
    std::vector<double> c(nq_), d(nq_);  // the Thomas algorithm's modified coefficients
    const LineRows& r = line_rows_;
    for (int b2 = p2_range_[0]; b2 < p2_range_[1]; ++b2)
      for (int a = 0; a < n1; ++a) {
        double* f = data + (std::size_t(b2 - p2_range_[0]) * n1 + a) * nq_;
        const double lambda = m1_.eigenvalues[a] + m2_.eigenvalues[b2];
        // The pressure's mean mode (lambda = 0, singular) takes x_0 = 0 instead of its first
        // row, which holds anyway as the right-hand side sums to zero.
        const bool singular = shift_ == 0 && a == 0 && b2 == 0;
        const double first = r.diagonal[0] + r.modes[0] * lambda;
        c[0] = singular ? 0 : r.upper[0] / first;
        d[0] = singular ? 0 : f[0] / first;
        for (int j = 1; j < nq_; ++j) {
          const double pivot = r.diagonal[j] + r.modes[j] * lambda - r.lower[j] * c[j - 1];
          c[j] = r.upper[j] / pivot;
          d[j] = (f[j] - r.lower[j] * d[j - 1]) / pivot;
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
    transform(data, false);
    PetscInt local;
    PETSC_CHECK(VecGetLocalSize(planes_, &local));
    const double scale = m1_.scale * m2_.scale;
    if (scale != 1)
      for (PetscInt k = 0; k < local; ++k) data[k] *= scale;
    PETSC_CHECK(VecRestoreArray(planes_, &data));
  }
  PETSC_CHECK(VecScatterBegin(grid_to_planes_, planes_, x, INSERT_VALUES, SCATTER_REVERSE));
  PETSC_CHECK(VecScatterEnd(grid_to_planes_, planes_, x, INSERT_VALUES, SCATTER_REVERSE));
  if (shift_ == 0) {  // the pressure: zero mean
    PetscScalar sum;
    PETSC_CHECK(VecSum(x, &sum));
    PETSC_CHECK(VecShift(x, -sum / (double(nq_) * n1 * n2)));
  }
}

}  // namespace shapeflow::flow

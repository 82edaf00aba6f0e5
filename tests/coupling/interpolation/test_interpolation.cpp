// coupling/interpolation: the trilinear and the 27-point (paper eq 20) interpolations of every
// staggered component on analytic fields. Exactness: trilinear reproduces linear fields and the
// 27-point polynomial quadratic ones, on stretched grids and next to walls; order: on a smooth
// periodic field the error falls as h^2 and h^3 (issue 7).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/error.hpp"
#include "coupling/interpolation/interpolation.hpp"
#include "flow/field_access.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling {
namespace {

using Field = std::function<double(const Vec3&)>;

// Component c of `f` at its nodes, ghosts beyond walls included (at their nodes, on the wall:
// what flow::NavierStokes::fill_boundary_ghosts gives for a wall moving with f's values).
struct SampledField {
  SampledField(const flow::StaggeredGrid& grid, int c, const Field& f) : grid_(grid) {
    PETSC_CHECK(DMCreateGlobalVector(grid.dm(), &global_));
    {
      flow::OwnedField owned(grid.dm(), global_);
      const auto& r = grid.owned();
      for (int k = r.begin[2]; k < r.end[2]; ++k)
        for (int j = r.begin[1]; j < r.end[1]; ++j)
          for (int i = r.begin[0]; i < r.end[0]; ++i) owned(i, j, k) = f(grid.position(c, i, j, k));
    }
    local_ = std::make_unique<flow::LocalField>(grid.dm(), global_);
    const auto& g = grid.ghosted();
    for (int k = g.begin[2]; k < g.end[2]; ++k)
      for (int j = g.begin[1]; j < g.end[1]; ++j)
        for (int i = g.begin[0]; i < g.end[0]; ++i) {
          const int index[3] = {i, j, k};
          bool beyond = false;
          for (int d = 0; d < 3; ++d)
            beyond |= !grid.periodic(d) && (index[d] < 0 || index[d] >= grid.cells(d));
          if (beyond) (*local_)(i, j, k) = f(grid.position(c, i, j, k));
        }
  }
  ~SampledField() {
    local_.reset();
    VecDestroy(&global_);
  }
  const flow::LocalField& local() const { return *local_; }

 private:
  const flow::StaggeredGrid& grid_;
  Vec global_ = nullptr;
  std::unique_ptr<flow::LocalField> local_;
};

// The largest of check(c, sampled field, x) over `points` random points of the box and every
// component c of `f` sampled at its nodes.
template <class Check>
double worst_at_random_points(const flow::StaggeredGrid& grid, const Field& f, int points,
                              unsigned seed, Check&& check) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int c : {0, 1, 2, flow::pressure}) {
    const SampledField field(grid, c, f);
    for (int n = 0; n < points; ++n) {
      Vec3 x;
      for (int d = 0; d < 3; ++d) x(d) = grid.axis(d).lower() + u(random) * grid.axis(d).length();
      worst = std::max(worst, check(c, field.local(), x));
    }
  }
  return worst;
}

// The largest interpolation error of `f`, all components.
double largest_error(const flow::StaggeredGrid& grid, const Interpolation& scheme, const Field& f,
                     int points = 400) {
  return worst_at_random_points(grid, f, points, 7,
                                [&](int c, const flow::LocalField& field, const Vec3& x) {
                                  return std::abs(scheme.value(grid, c, field, x) - f(x));
                                });
}

flow::StaggeredGrid walled_stretched_grid() {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  for (int d = 0; d < 3; ++d) b.side[d][0] = b.side[d][1] = flow::BoundaryCondition::wall();
  return flow::StaggeredGrid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 1, 7), flow::Axis::stretched(0, 2, 0.8, 1.2, 0.1, 1.15),
       flow::Axis::uniform(-0.5, 0.5, 6)},
      b);
}

TEST(Interpolation, TrilinearIsExactForLinearFieldsNextToWallsOnStretchedGrids) {
  const auto grid = walled_stretched_grid();
  const auto scheme = make_interpolation("trilinear");
  const double e = largest_error(
      grid, *scheme, [](const Vec3& x) { return 1.5 - 2 * x.x() + 0.7 * x.y() + 3 * x.z(); });
  EXPECT_LT(e, 1e-12);
}

TEST(Interpolation, TriquadraticIsExactForQuadraticFieldsNextToWallsOnStretchedGrids) {
  const auto grid = walled_stretched_grid();
  const auto scheme = make_interpolation("triquadratic");
  // Powers up to 2 in each direction: the 27 terms of eq 20 hold x^2 y^2 z^2 too.
  const double e = largest_error(grid, *scheme, [](const Vec3& x) {
    return 1 + x.x() - 2 * x.y() * x.y() + x.x() * x.z() +
           3 * x.x() * x.x() * x.y() * x.y() * x.z() * x.z();
  });
  EXPECT_LT(e, 1e-11);
  // A cubic it cannot reproduce: the test would notice a scheme of higher degree posing as this.
  const double cubic =
      largest_error(grid, *scheme, [](const Vec3& x) { return x.x() * x.x() * x.x(); });
  EXPECT_GT(cubic, 1e-6);
}

// The unit cube, periodic in every direction, n cells a side.
flow::StaggeredGrid periodic_unit_box(int n) {
  return flow::StaggeredGrid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 1, n, true), flow::Axis::uniform(0, 1, n, true),
       flow::Axis::uniform(0, 1, n, true)},
      flow::Boundaries::all_periodic());
}

// The observed order between grids of 32 and 64 cells per period on a smooth periodic field (16
// to 32 is not yet asymptotic for the 27-point scheme: 2.78).
double observed_order(const std::string& name) {
  const Field f = [](const Vec3& x) {
    return std::sin(2 * pi * x.x()) * std::cos(2 * pi * x.y()) * std::sin(2 * pi * x.z() + 0.3) +
           0.5 * std::cos(2 * pi * (x.x() + x.y()));
  };
  const auto scheme = make_interpolation(name);
  double e[2];
  for (int level = 0; level < 2; ++level) {
    const flow::StaggeredGrid grid = periodic_unit_box(32 << level);
    e[level] = largest_error(grid, *scheme, f, 1000);
  }
  std::printf("%s: largest error %.3e (32 cells), %.3e (64 cells), order %.2f\n", name.c_str(),
              e[0], e[1], std::log2(e[0] / e[1]));
  return std::log2(e[0] / e[1]);
}

TEST(Interpolation, TrilinearIsSecondOrder) {
  const double order = observed_order("trilinear");
  EXPECT_GT(order, 1.85);
  EXPECT_LT(order, 2.3);
}

TEST(Interpolation, TriquadraticIsThirdOrder) {
  const double order = observed_order("triquadratic");
  EXPECT_GT(order, 2.8);
  EXPECT_LT(order, 3.4);
}

// The largest error of the derivatives along every direction, all components.
double largest_gradient_error(const flow::StaggeredGrid& grid, const Interpolation& scheme,
                              const Field& f, const std::function<Vec3(const Vec3&)>& gradient,
                              int points = 300) {
  return worst_at_random_points(
      grid, f, points, 11, [&](int c, const flow::LocalField& field, const Vec3& x) {
        double worst = 0;
        for (int d = 0; d < 3; ++d)
          worst =
              std::max(worst, std::abs(scheme.derivative(grid, c, field, x, d) - gradient(x)(d)));
        return worst;
      });
}

TEST(Interpolation, GradientsAreExactForTheFieldsEachSchemeReproduces) {
  const auto grid = walled_stretched_grid();
  const double linear = largest_gradient_error(
      grid, *make_interpolation("trilinear"),
      [](const Vec3& x) { return 1.5 - 2 * x.x() + 0.7 * x.y() + 3 * x.z(); },
      [](const Vec3&) { return Vec3(-2, 0.7, 3); });
  EXPECT_LT(linear, 1e-11);
  const double quadratic = largest_gradient_error(
      grid, *make_interpolation("triquadratic"),
      [](const Vec3& x) {
        return x.x() * x.x() * x.y() - 2 * x.y() * x.y() * x.z() + x.z() * x.z();
      },
      [](const Vec3& x) {
        return Vec3(2 * x.x() * x.y(), x.x() * x.x() - 4 * x.y() * x.z(),
                    -2 * x.y() * x.y() + 2 * x.z());
      });
  EXPECT_LT(quadratic, 1e-10);
}

TEST(Interpolation, GradientsAreFirstAndSecondOrder) {
  const Field f = [](const Vec3& x) {
    return std::sin(2 * pi * x.x()) * std::cos(2 * pi * x.y()) * std::sin(2 * pi * x.z() + 0.3);
  };
  const auto gradient = [](const Vec3& x) {
    const double k = 2 * pi, sx = std::sin(k * x.x()), cx = std::cos(k * x.x()),
                 sy = std::sin(k * x.y()), cy = std::cos(k * x.y()), sz = std::sin(k * x.z() + 0.3),
                 cz = std::cos(k * x.z() + 0.3);
    return Vec3(k * cx * cy * sz, -k * sx * sy * sz, k * sx * cy * cz);
  };
  for (const auto& [name, expected] :
       {std::pair{"trilinear", 1.0}, std::pair{"triquadratic", 2.0}}) {
    double e[2];
    for (int level = 0; level < 2; ++level) {
      const flow::StaggeredGrid grid = periodic_unit_box(32 << level);
      e[level] = largest_gradient_error(grid, *make_interpolation(name), f, gradient);
    }
    const double order = std::log2(e[0] / e[1]);
    std::printf("%s gradient: largest error %.3e, %.3e, order %.2f\n", name, e[0], e[1], order);
    EXPECT_GT(order, expected - 0.15) << name;
    EXPECT_LT(order, expected + 0.4) << name;
  }
}

TEST(Interpolation, UnknownSchemeIsRefused) {
  EXPECT_THROW(make_interpolation("cubic"), InputError);
}

}  // namespace
}  // namespace shapeflow::coupling

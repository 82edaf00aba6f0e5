// The checked Krylov solve: a CG solve whose preconditioner is indefinite breaks down
// (KSP_DIVERGED_INDEFINITE_PC: Hestenes-Stiefel's recurrence needs (r, M^-1 r) of one sign) and is
// redone by GMRES, which needs no definiteness (Saad 2003, section 9.3), to the same tolerance;
// other failures are errors that say what failed. The system is the 1D Dirichlet Laplacian,
// symmetric positive definite, its exact solution known; the indefinite preconditioner is Jacobi
// with the signs of half the unknowns turned. PETSc's CG sees it when (r, M^-1 r) changes sign
// between iterations (a definite one of either sign would not stop it). Built into the serial and
// 2-rank flow tests.
#include <gtest/gtest.h>
#include <petscksp.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "flow/krylov_solve.hpp"

namespace shapeflow::flow {
namespace {

// Fewer than GMRES's restart length (30): unrestarted GMRES ends in at most this many steps.
constexpr PetscInt unknowns = 24;

// Jacobi with the upper half of the unknowns' signs turned: symmetric and indefinite.
PetscErrorCode split_sign_jacobi(PC, Vec r, Vec z) {
  PetscFunctionBeginUser;
  PetscInt first, last;
  PetscCall(VecGetOwnershipRange(r, &first, &last));
  const PetscScalar* in;
  PetscScalar* out;
  PetscCall(VecGetArrayRead(r, &in));
  PetscCall(VecGetArray(z, &out));
  for (PetscInt i = first; i < last; ++i)
    out[i - first] = (i < unknowns / 2 ? 0.5 : -0.5) * in[i - first];
  PetscCall(VecRestoreArray(z, &out));
  PetscCall(VecRestoreArrayRead(r, &in));
  PetscFunctionReturn(0);
}

struct System {
  PetscMatHandle matrix;
  PetscVecHandle exact, rhs, solution;
  PetscKspHandle ksp;

  // tridiag(-1, 2, -1), b = A x for x_i = sin(3 i / n) + i / n; the preconditioner plain
  // Jacobi or the indefinite one above.
  System(KSPType type, bool indefinite, PetscInt max_iterations = 1000) {
    PETSC_CHECK(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, unknowns, unknowns, 3,
                             nullptr, 1, nullptr, matrix.out()));
    PetscInt first, last;
    PETSC_CHECK(MatGetOwnershipRange(matrix, &first, &last));
    for (PetscInt i = first; i < last; ++i) {
      PETSC_CHECK(MatSetValue(matrix, i, i, 2.0, INSERT_VALUES));
      if (i > 0) PETSC_CHECK(MatSetValue(matrix, i, i - 1, -1.0, INSERT_VALUES));
      if (i + 1 < unknowns) PETSC_CHECK(MatSetValue(matrix, i, i + 1, -1.0, INSERT_VALUES));
    }
    PETSC_CHECK(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
    PETSC_CHECK(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
    PETSC_CHECK(MatCreateVecs(matrix, exact.out(), rhs.out()));
    PETSC_CHECK(VecDuplicate(exact, solution.out()));
    for (PetscInt i = first; i < last; ++i)
      PETSC_CHECK(VecSetValue(exact, i, std::sin(3.0 * i / unknowns) + double(i) / unknowns,
                              INSERT_VALUES));
    PETSC_CHECK(VecAssemblyBegin(exact));
    PETSC_CHECK(VecAssemblyEnd(exact));
    PETSC_CHECK(MatMult(matrix, exact, rhs));
    PETSC_CHECK(VecSet(solution, 0.0));

    PETSC_CHECK(KSPCreate(PETSC_COMM_WORLD, ksp.out()));
    PETSC_CHECK(KSPSetOperators(ksp, matrix, matrix));
    PETSC_CHECK(KSPSetOptionsPrefix(ksp, "test_"));
    PETSC_CHECK(KSPSetType(ksp, type));
    PETSC_CHECK(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, max_iterations));
    PC pc;
    PETSC_CHECK(KSPGetPC(ksp, &pc));
    if (indefinite) {
      PETSC_CHECK(PCSetType(pc, PCSHELL));
      PETSC_CHECK(PCShellSetApply(pc, split_sign_jacobi));
    } else {
      PETSC_CHECK(PCSetType(pc, PCJACOBI));
    }
  }

  double relative_error() const {
    PetscVecHandle difference;
    PETSC_CHECK(VecDuplicate(solution, difference.out()));
    PETSC_CHECK(VecWAXPY(difference, -1.0, exact, solution));
    PetscReal error, size;
    PETSC_CHECK(VecNorm(difference, NORM_2, &error));
    PETSC_CHECK(VecNorm(exact, NORM_2, &size));
    return error / size;
  }

  std::string type() const {
    KSPType t;
    PETSC_CHECK(KSPGetType(ksp, &t));
    return t;
  }
};

std::string message_of(System& s) {
  try {
    checked_solve(s.ksp, s.rhs, s.solution, "test", 7);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(KrylovSolve, CgWithAPositivePreconditionerSolvesAndStaysCg) {
  System s(KSPCG, false);
  const SolveReport report = checked_solve(s.ksp, s.rhs, s.solution, "test", 1);
  EXPECT_TRUE(report.cg_breakdown.empty());
  EXPECT_EQ(s.type(), KSPCG);
  // CG in exact arithmetic ends in at most n iterations; rtol 1e-10 of a condition number
  // ~ (2n / pi)^2 = 230 leaves an error below 1e-7.
  EXPECT_LE(report.iterations, unknowns);
  EXPECT_LT(s.relative_error(), 1e-7);
}

TEST(KrylovSolve, CgBreakdownIsRedoneByGmresWhichStays) {
  System s(KSPCG, true);
  const SolveReport report = checked_solve(s.ksp, s.rhs, s.solution, "test", 1);
  EXPECT_NE(report.cg_breakdown.find("DIVERGED_INDEFINITE_PC"), std::string::npos)
      << report.cg_breakdown;
  EXPECT_EQ(s.type(), KSPGMRES);
  EXPECT_GT(report.iterations, 0);
  EXPECT_LT(s.relative_error(), 1e-7);  // the tolerance of the positive case above

  // The next solve starts from a new guess and is GMRES's from the start: no breakdown reported.
  PETSC_CHECK(VecSet(s.solution, 0.0));
  const SolveReport next = checked_solve(s.ksp, s.rhs, s.solution, "test", 2);
  EXPECT_TRUE(next.cg_breakdown.empty());
  EXPECT_LT(s.relative_error(), 1e-7);
}

TEST(KrylovSolve, GmresFailingAfterTheBreakdownNamesBoth) {
  System s(KSPCG, true, 4);  // four iterations cannot reach 1e-10 on 24 unknowns
  const std::string message = message_of(s);
  EXPECT_NE(message.find("step 7"), std::string::npos) << message;
  EXPECT_NE(message.find("test solve"), std::string::npos) << message;
  EXPECT_NE(message.find("CG broke down (DIVERGED_INDEFINITE_PC"), std::string::npos) << message;
  EXPECT_NE(message.find("GMRES from the same start diverged too (DIVERGED_ITS after 4"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("loosen -test_ksp_rtol"), std::string::npos) << message;
  EXPECT_NE(message.find("-test_pc_type"), std::string::npos) << message;
}

TEST(KrylovSolve, OtherFailuresAreErrorsWithoutAFallback) {
  System s(KSPGMRES, false, 2);
  const std::string message = message_of(s);
  EXPECT_NE(message.find("step 7: the test solve diverged (DIVERGED_ITS after 2 iterations"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("CG"), std::string::npos) << message;
  EXPECT_EQ(s.type(), KSPGMRES);
}

}  // namespace
}  // namespace shapeflow::flow

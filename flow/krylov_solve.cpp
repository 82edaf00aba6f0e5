#include "flow/krylov_solve.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/runtime/petsc_handles.hpp"

namespace shapeflow::flow {

namespace {
struct Outcome {
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  SolveReport report;
};

Outcome run(KSP ksp, Vec rhs, Vec solution) {
  Outcome o;
  PETSC_CHECK(KSPSolve(ksp, rhs, solution));
  PETSC_CHECK(KSPGetConvergedReason(ksp, &o.reason));
  PetscInt iterations;
  PETSC_CHECK(KSPGetIterationNumber(ksp, &iterations));
  PETSC_CHECK(KSPGetResidualNorm(ksp, &o.report.residual));
  o.report.iterations = int(iterations);
  return o;
}

std::string describe(const Outcome& o) {
  return fmt::format("{} after {} iterations, residual {:.3e}", KSPConvergedReasons[o.reason],
                     o.report.iterations, o.report.residual);
}

bool is_type(KSP ksp, KSPType wanted) {
  PetscBool match = PETSC_FALSE;
  PETSC_CHECK(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(ksp), wanted, &match));
  return match == PETSC_TRUE;
}

// Where a solve stalls: near rounding, the tolerance is out of reach; far from it, the
// preconditioner does not suit the operator.
std::string stall_hint(KSP ksp) {
  const char* prefix = nullptr;
  PETSC_CHECK(KSPGetOptionsPrefix(ksp, &prefix));
  const std::string p = prefix ? prefix : "";
  return fmt::format(
      "; if the residual is near rounding, loosen -{0}ksp_rtol; if not, the preconditioner "
      "does not suit the system (-{0}pc_type, -{0}ksp_type, -{0}ksp_gmres_restart)",
      p);
}
}  // namespace

SolveReport checked_solve(KSP ksp, Vec rhs, Vec solution, const std::string& what, long step) {
  const bool cg = is_type(ksp, KSPCG);
  PetscVecHandle guess;
  if (cg) {
    PETSC_CHECK(VecDuplicate(solution, guess.out()));
    PETSC_CHECK(VecCopy(solution, guess));
  }
  Outcome o = run(ksp, rhs, solution);
  if (cg && o.reason == KSP_DIVERGED_INDEFINITE_PC) {
    const std::string breakdown = describe(o);
    PETSC_CHECK(VecCopy(guess, solution));
    PETSC_CHECK(KSPSetType(ksp, KSPGMRES));
    o = run(ksp, rhs, solution);
    if (o.reason < 0)
      throw Error(fmt::format(
          "step {}: the {} solve diverged: CG broke down ({}), and GMRES from the same start "
          "diverged too ({}){}",
          step, what, breakdown, describe(o), stall_hint(ksp)));
    o.report.cg_breakdown = breakdown;
  }
  if (o.reason < 0)
    throw Error(fmt::format("step {}: the {} solve diverged ({}){}", step, what, describe(o),
                            o.reason == KSP_DIVERGED_ITS || o.reason == KSP_DIVERGED_INDEFINITE_PC
                                ? stall_hint(ksp)
                                : std::string()));
  return o.report;
}

}  // namespace shapeflow::flow

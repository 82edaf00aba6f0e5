#pragma once
// A checked Krylov solve of one of the flow's systems, with one recovery.
//
// CG needs a preconditioner that is positive definite. BoomerAMG with Chebyshev smoothing is so
// only approximately, and on the volume-averaged pressure operator of a fluidized bed (its
// coefficients follow the voidage) CG once broke down with KSP_DIVERGED_INDEFINITE_PC after four
// iterations at a residual of 0.12, far from any tolerance (docs/coupling.md, "The pressure solve
// of a bed"). GMRES asks nothing of the preconditioner's definiteness (Saad 2003, section 9.3), so
// a CG solve that breaks down this way is redone by GMRES from the same initial guess, and the
// solver stays GMRES from then on: the operator that broke CG once is likely to again, and a run
// that changed method back and forth would be harder to reproduce. The report says when it
// happened. Any other failure, or a failure of GMRES, is an Error naming the step, the system,
// the reason, the iterations and the residual.
#include <petscksp.h>

#include <string>

namespace shapeflow::flow {

struct SolveReport {
  int iterations = 0;
  double residual = 0;
  // Set when CG broke down in this solve and GMRES did it: what CG reported, for the log.
  std::string cg_breakdown;
};

// Solves with ksp (its operators, tolerances and initial-guess setting as they are); what names
// the system in errors ("pressure", "velocity") and step the time step.
SolveReport checked_solve(KSP ksp, Vec rhs, Vec solution, const std::string& what, long step);

}  // namespace shapeflow::flow

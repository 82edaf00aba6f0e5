#pragma once
// The undisturbed fluid at particles from the flow solver's fields (the Euler-Lagrange step of
// the paper's section 5): each velocity component and its derivatives by the chosen scheme on its
// own nodes, the vorticity from them, and the pressure gradient (the solver's pressure is per unit
// density: times the fluid density). Holds ghosted copies of the fields, taken at construction
// (collective): build one per fluid step. In volume-averaged flow the voidage around the particle
// comes from the cell field, trilinear (a convex combination: it stays in (0, 1]). Next to a
// wall the pressure is the line through the two cells beside it, and in volume-averaged flow a
// side's velocity (a flux) is divided by the voidage of the cell beside it (grid_fluid.cpp).
#include <array>
#include <memory>

#include "coupling/forces/hydrodynamic_model.hpp"
#include "coupling/interpolation/interpolation.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::coupling {

class GridFluid {
 public:
  // `voidage`: per cell (a global vector), or nullptr in a dilute flow (eps = 1).
  GridFluid(const flow::NavierStokes& flow, const Interpolation& scheme, double density,
            Vec voidage = nullptr);
  // At a point of this rank's cells.
  FluidAtParticle at(const Vec3& x) const;

 private:
  const flow::StaggeredGrid& grid_;
  const Interpolation& scheme_;
  double density_;
  std::array<std::unique_ptr<flow::LocalField>, 4> fields_;  // u, v, w, p
  std::unique_ptr<flow::LocalField> voidage_;
};

}  // namespace shapeflow::coupling

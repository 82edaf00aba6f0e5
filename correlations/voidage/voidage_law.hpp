#pragma once
// Drag in dense suspensions (issue 8, references.md "Unresolved CFD-DEM"): how the drag on a
// particle grows as its neighbours crowd it. Every law is written in one normalisation, that of
// van der Hoef et al. 2005 and Beetstra et al. 2007:
//   F(eps, Re_s) = F_d / (3 pi mu d U_s),   U_s = eps |u - v|,   Re_s = rho U_s d / mu,
// the drag F_d on a particle at voidage eps over the Stokes drag at the superficial slip velocity
// U_s. F_d excludes the force of the mean pressure gradient, which the pressure-gradient force
// (paper eq 2) adds: in a fixed bed -grad p eps = n F_d (n particles per volume). A law's factor
//   correction(eps, Re_s) = F(eps, Re_s) / F(1, Re_s)
// multiplies a single-particle correlation's drag evaluated at U_s (the orientation-dependent
// tables of the fitting stage), so that a spheroid in a bed keeps its own angle dependence.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace shapeflow::correlations {

class VoidageLaw {
 public:
  virtual ~VoidageLaw() = default;
  virtual std::string_view name() const = 0;
  // F(eps, Re_s) as above; voidage in (0, 1], Re_s >= 0.
  virtual double normalised_drag(double voidage, double re) const = 0;
  // The law's own drag on the particle alone at the same U_s, F(1, Re_s).
  virtual double isolated_drag(double re) const = 0;
  double correction(double voidage, double re) const {
    return normalised_drag(voidage, re) / isolated_drag(re);
  }
};

using VoidageLawPtr = std::unique_ptr<VoidageLaw>;

std::vector<std::string> voidage_law_names();
// nullptr when the name is not a law.
VoidageLawPtr make_voidage_law(const std::string& name);

}  // namespace shapeflow::correlations

#pragma once
// Sub-grid models of the LES, one class each, chosen by name (FlowSettings::subgrid_model):
// "none" (DNS: no model) and "smagorinsky" (the paper's eqs 15 to 19, with Van Driest damping).
// A model gives the eddy viscosity nu_SGS (kinematic) at the cell centres from the resolved
// velocity; the solver adds the divergence of the sub-grid stress 2 nu_SGS S_ij to the explicit
// (AB2) part of the momentum equation (flow/les/subgrid_stress.hpp).
#include <memory>
#include <string>
#include <vector>

#include "flow/convection.hpp"
#include "flow/field_access.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::flow {

struct SubgridSettings {
  std::string model = "none";
  double smagorinsky_constant = 0.1;  // C_SGS of eq 17 (0.1 for channel flows, Moin & Kim 1982)
  double van_driest_constant = 25;    // A_0^+ of eq 18
};

// The friction velocity of every wall side (sqrt of nu times the plane-averaged wall shear
// rate), 0 where a side is no wall. Collective.
using FrictionVelocities = std::array<std::array<double, 2>, 3>;

class SubgridModel {
 public:
  virtual ~SubgridModel() = default;
  virtual std::string name() const = 0;
  // Writes nu_SGS into the owned cells of `eddy_viscosity` (a global vector of the grid's DMDA),
  // from the velocity (local copies with their boundary ghosts filled). Collective.
  virtual void eddy_viscosity(const StaggeredGrid& grid, const VelocityView& u, double viscosity,
                              Vec eddy_viscosity) = 0;
  // The friction velocities found by the last call (all zero for models that need none).
  virtual const FrictionVelocities& friction_velocities() const = 0;
};

std::unique_ptr<SubgridModel> make_subgrid_model(const SubgridSettings& settings);
std::vector<std::string> subgrid_model_names();

// |S| = sqrt(2 S_ij S_ij) of the resolved velocity at the centre of cell n.
double strain_rate_magnitude(const StaggeredGrid& grid, const VelocityView& u,
                             const std::array<int, 3>& n);
// Per wall side, sqrt(nu |<du_t/dn>|): the tangential velocity's gradient between the wall and
// the first cell centres, averaged over the side. Collective.
FrictionVelocities friction_velocities(const StaggeredGrid& grid, const VelocityView& u,
                                       double viscosity);

}  // namespace shapeflow::flow

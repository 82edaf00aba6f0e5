# flow: incompressible Navier-Stokes on a staggered Cartesian grid distributed by PETSc. Depends on
# core only.
add_library(shapeflow_flow
  axis.cpp
  boundary.cpp
  staggered_grid.cpp
  laplacian.cpp
  convection.cpp
  channel_statistics.cpp
  les/subgrid_model.cpp
  les/smagorinsky.cpp
  les/subgrid_stress.cpp
  channel_case.cpp
  krylov_solve.cpp
  navier_stokes.cpp
  outflow.cpp
  diagnostics.cpp
  field_output.cpp
  checkpoint.cpp
  interpolated_start.cpp
  voidage_projection.cpp
  direct_solver.cpp
)
target_link_libraries(shapeflow_flow PUBLIC shapeflow_core PRIVATE PkgConfig::FFTW3)

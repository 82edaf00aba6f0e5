# coupling: Euler-Lagrange interpolation and spreading, hydrodynamic forces and torques from the
# correlations, the coupled time loop. Depends on flow, ibm (the flow frame of the coefficients),
# dem, correlations and core.
add_library(shapeflow_coupling
  interpolation/interpolation.cpp
  interpolation/trilinear.cpp
  interpolation/triquadratic.cpp
  forces/correlation_loads.cpp
  forces/jeffery_loads.cpp
  particle_loads.cpp
  grid_fluid.cpp
  momentum_source.cpp
  void_fraction.cpp
  kernel_pressure_gradient.cpp
  point_particle_coupling.cpp
  particle_case.cpp
  channel_particle_statistics.cpp
  bed_case.cpp
  distributor.cpp
  bed_statistics.cpp
  bed_momentum_balance.cpp
)
target_link_libraries(shapeflow_coupling PUBLIC shapeflow_ibm shapeflow_dem shapeflow_correlations)

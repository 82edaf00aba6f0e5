shapeflow_test(test_coupling_unit LABELS unit RANKS 1 LIBRARIES shapeflow_coupling SOURCES
  interpolation/test_interpolation.cpp
  test_grid_fluid.cpp
  test_momentum_source.cpp
  test_void_fraction.cpp
  test_kernel_pressure_gradient.cpp
  test_point_particle_coupling.cpp
  test_fixed_bed.cpp
  test_distributor.cpp
  test_bed_momentum_balance.cpp
  test_bed_statistics.cpp)

shapeflow_test(test_coupling_forces LABELS unit LIBRARIES shapeflow_coupling SOURCES
  forces/test_correlation_loads.cpp
  forces/test_jeffery_loads.cpp
  forces/test_forces_only.cpp
  test_particle_loads.cpp)

# The same fluid sampling, reactions, coupled steps and bed readings on one rank and split over
# two.
shapeflow_test(test_coupling_mpi LABELS unit RANKS 2 LIBRARIES shapeflow_coupling SOURCES
  test_grid_fluid.cpp
  test_momentum_source.cpp
  test_void_fraction.cpp
  test_kernel_pressure_gradient.cpp
  test_point_particle_coupling.cpp
  test_fixed_bed.cpp
  test_bed_statistics.cpp)

# Volume-averaged coupling through a distributor: one sphere hovering (5 minutes on 1 rank), a
# small bed's pressure-drop sweep.
shapeflow_test(test_coupling_validation LABELS validation RANKS 1 TIMEOUT 1800
  LIBRARIES shapeflow_coupling
  SOURCES test_terminal_settling.cpp test_minimum_fluidisation.cpp)

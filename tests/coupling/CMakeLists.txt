shapeflow_test(test_coupling_unit LABELS unit RANKS 1 LIBRARIES shapeflow_coupling SOURCES
  interpolation/test_interpolation.cpp)

shapeflow_test(test_coupling_forces LABELS unit LIBRARIES shapeflow_coupling SOURCES
  forces/test_correlation_loads.cpp
  forces/test_jeffery_loads.cpp
  test_particle_loads.cpp)

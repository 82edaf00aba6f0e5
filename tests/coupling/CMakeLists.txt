shapeflow_test(test_coupling_unit LABELS unit RANKS 1 LIBRARIES shapeflow_coupling SOURCES
  interpolation/test_interpolation.cpp)

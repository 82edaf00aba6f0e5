shapeflow_test(test_flow_unit LABELS unit RANKS 1 LIBRARIES shapeflow_flow SOURCES
  test_navier_stokes.cpp
  test_interpolated_start.cpp
  test_convection.cpp
  test_voidage_projection.cpp
  les/test_smagorinsky.cpp
  test_channel_statistics.cpp
  test_channel_case.cpp
  test_field_output.cpp
  test_direct_solver.cpp
  test_krylov_solve.cpp)

shapeflow_test(test_flow_mpi LABELS unit RANKS 2 LIBRARIES shapeflow_flow SOURCES
  test_navier_stokes_mpi.cpp
  test_interpolated_start.cpp
  test_voidage_projection.cpp
  test_channel_statistics.cpp
  test_channel_case.cpp
  test_field_output.cpp
  test_direct_solver.cpp
  test_krylov_solve.cpp)

shapeflow_test(test_flow_axis LABELS unit LIBRARIES shapeflow_flow SOURCES test_axis.cpp)

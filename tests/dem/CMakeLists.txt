shapeflow_test(test_dem_unit LABELS unit LIBRARIES shapeflow_dem SOURCES
  rotation/test_rotation_integrators.cpp
  contact/test_normal_walton_braun.cpp
  contact/test_tangential_mindlin.cpp
  test_wall.cpp
  test_hard_wall.cpp
  test_hard_collision.cpp
  test_neighbour_list.cpp
  test_system.cpp
  test_placement.cpp
  ../core/shapes/mesh_fixtures.cpp)

shapeflow_test(test_dem_regression LABELS regression LIBRARIES shapeflow_dem SOURCES
  test_clump_impacts.cpp)

# The distributed DEM against one rank: under mpirun -n 2 and -n 4 (oversubscribed here).
shapeflow_test(test_dem_mpi LABELS regression LIBRARIES shapeflow_dem RANKS 2 SOURCES
  test_system_mpi.cpp)
add_test(NAME test_dem_mpi_np4 COMMAND ${SHAPEFLOW_MPIEXEC} -n 4 $<TARGET_FILE:test_dem_mpi>)
set_tests_properties(test_dem_mpi_np4 PROPERTIES LABELS "regression;mpi" PROCESSORS 2 TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

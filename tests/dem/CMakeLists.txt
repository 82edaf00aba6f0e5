shapeflow_test(test_dem_unit LABELS unit LIBRARIES shapeflow_dem SOURCES
  rotation/test_rotation_integrators.cpp
  contact/test_normal_walton_braun.cpp
  contact/test_tangential_mindlin.cpp
  test_wall.cpp
  test_neighbour_list.cpp
  test_system.cpp)

shapeflow_test(test_dem_regression LABELS regression LIBRARIES shapeflow_dem SOURCES
  test_clump_impacts.cpp)

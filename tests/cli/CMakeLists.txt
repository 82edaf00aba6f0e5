# The test programs that start shapeflow must not start MPI themselves (a child of an MPI process
# cannot start its own): the fit tests write their campaigns as CSV.
shapeflow_test(test_cli LABELS unit LIBRARIES shapeflow_correlations SOURCES test_command_shape.cpp
  test_command_correlation.cpp test_command_fit.cpp test_command_extrapolate.cpp
  ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli shapeflow)

# Whole DEM runs: a few seconds each, in the default suite but not under the sanitizers.
shapeflow_test(test_cli_dem LABELS regression SOURCES test_command_dem.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli_dem PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli_dem shapeflow)

# Short DNS runs on coarse grids (the driver, not the physics): regression, not under sanitizers.
shapeflow_test(test_cli_ibm LABELS regression SOURCES test_command_ibm.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli_ibm PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli_ibm shapeflow)

# Whole campaigns of tiny DNS points (seconds each): regression, not under sanitizers.
shapeflow_test(test_cli_sweep LABELS regression SOURCES test_command_sweep.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli_sweep PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli_sweep shapeflow)

# Short channel flows, with particles on one rank and on two: regression, not under sanitizers.
shapeflow_test(test_cli_channel LABELS regression SOURCES test_command_channel.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli_channel PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli_channel shapeflow)

# The LES of the channel against MKM (an hour on two ranks): make validate.
shapeflow_test(test_channel_les_validation LABELS validation TIMEOUT 10800 SOURCES
  test_channel_les_validation.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_channel_les_validation PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_channel_les_validation shapeflow)

# Short fluidized beds, on one rank and on two: regression, not under sanitizers.
shapeflow_test(test_cli_bed LABELS regression SOURCES test_command_bed.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli_bed PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli_bed shapeflow)

# A fluidized bed carries its weight (a minute): make validate.
shapeflow_test(test_bed_validation LABELS validation SOURCES test_bed_validation.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_bed_validation PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_bed_validation shapeflow)

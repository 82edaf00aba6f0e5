shapeflow_test(test_cli LABELS unit SOURCES test_command_shape.cpp ../core/shapes/mesh_fixtures.cpp)
target_compile_definitions(test_cli PRIVATE SHAPEFLOW_BINARY="$<TARGET_FILE:shapeflow>")
add_dependencies(test_cli shapeflow)

add_executable(shapeflow main.cpp command.cpp command_shape.cpp)
target_link_libraries(shapeflow PRIVATE shapeflow_core CLI11::CLI11)

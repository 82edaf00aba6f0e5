# The code version recorded in every output file: `git describe` of the source tree, with a
# "-dirty" suffix for uncommitted changes. Refreshed at every build.
set(SHAPEFLOW_VERSION_FILE ${CMAKE_BINARY_DIR}/generated/core/version_generated.hpp)
add_custom_target(shapeflow_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SHAPEFLOW_VERSION_FILE}
          -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${SHAPEFLOW_VERSION_FILE}
  COMMENT "Recording the code version")

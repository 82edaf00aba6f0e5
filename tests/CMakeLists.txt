# Tests mirror the source tree: tests/core/shapes/test_spheroid.cpp tests core/shapes/spheroid.cpp.
# Labels: unit (fast, also built with sanitizers), mpi (run under mpirun), validation and slow
# (`make validate` only).
include(GoogleTest)

add_library(shapeflow_test_main OBJECT test_main.cpp)
target_link_libraries(shapeflow_test_main PUBLIC shapeflow_core GTest::gtest)
add_library(shapeflow_test_main_mpi OBJECT test_main_mpi.cpp)
target_link_libraries(shapeflow_test_main_mpi PUBLIC shapeflow_core GTest::gtest)

set(SHAPEFLOW_MPIEXEC ${MPIEXEC_EXECUTABLE} --oversubscribe)

# shapeflow_test(NAME SOURCES a.cpp b.cpp LABELS unit [RANKS 2])
function(shapeflow_test name)
  cmake_parse_arguments(T "" "RANKS;TIMEOUT" "SOURCES;LABELS;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_RANKS)
    target_link_libraries(${name} PRIVATE shapeflow_test_main_mpi ${T_LIBRARIES})
  else()
    target_link_libraries(${name} PRIVATE shapeflow_test_main ${T_LIBRARIES})
  endif()
  target_compile_definitions(${name} PRIVATE SHAPEFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(SHAPEFLOW_SANITIZE)
    # AddressSanitizer and UBSan run the same tests 3 to 10 times slower: a limit meant to catch
    # a hang must not catch the instrumentation (test_flow_unit took over 300 s under ASan on a
    # loaded 2-core machine, 43 s in the release build beside it).
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")
  endif()
  if(T_RANKS)
    add_test(NAME ${name}_np${T_RANKS}
             COMMAND ${SHAPEFLOW_MPIEXEC} -n ${T_RANKS} $<TARGET_FILE:${name}>)
    # CI runs as root in a container; Open MPI refuses that unless told (also for plain ctest).
    set_tests_properties(${name}_np${T_RANKS} PROPERTIES LABELS "${T_LABELS};mpi"
                         PROCESSORS ${T_RANKS} TIMEOUT ${T_TIMEOUT}
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(flow)
add_subdirectory(ibm)
add_subdirectory(dem)
add_subdirectory(correlations)
add_subdirectory(coupling)
add_subdirectory(cli/sweep)
if(NOT SHAPEFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(cli)
endif()

# The sweep's locks, with flock wrapped so that a test can make it fail as a file system without
# locks does. They need no shapeflow binary, so the sanitizer job builds them too (tests/CMakeLists.txt).
shapeflow_test(test_sweep_locks LABELS unit SOURCES test_sweep_locks.cpp ../../../cli/sweep/sweep_locks.cpp)
target_link_options(test_sweep_locks PRIVATE -Wl,--wrap=flock)

// The main of the serial test programs. MPI is not started: these tests need none, and the
// sanitizer build then checks them for leaks without the MPI runtime's start-up allocations.
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

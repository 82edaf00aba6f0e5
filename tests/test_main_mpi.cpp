// The main of the MPI test programs: MPI and PETSc are up for the whole run, and only rank 0
// prints (every rank with SHAPEFLOW_TEST_ALL_RANKS=1 in the environment, to see a failure that
// only one rank has).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/runtime/runtime.hpp"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  shapeflow::Runtime runtime;
  if (shapeflow::Runtime::rank() != 0 && !std::getenv("SHAPEFLOW_TEST_ALL_RANKS")) {
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}

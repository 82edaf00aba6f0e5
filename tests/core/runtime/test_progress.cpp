#include <gtest/gtest.h>

#include "core/runtime/progress.hpp"

namespace shapeflow {
namespace {

TEST(Progress, LineShowsStepTimeRateAndTimeLeft) {
  const Progress p("ibm", 1000, 30.0);
  const std::string line = p.line(250, 0.125, 10.0);
  EXPECT_NE(line.find("step 250/1000 (25%)"), std::string::npos) << line;
  EXPECT_NE(line.find("t = 0.125,"), std::string::npos) << line;
  EXPECT_NE(line.find("25 steps/s"), std::string::npos) << line;
  EXPECT_NE(line.find("10s elapsed, 30s left"), std::string::npos) << line;
}

}  // namespace
}  // namespace shapeflow

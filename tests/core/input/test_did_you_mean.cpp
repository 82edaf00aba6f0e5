#include <gtest/gtest.h>

#include "core/input/did_you_mean.hpp"

namespace shapeflow {
namespace {

TEST(DidYouMean, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook example
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(DidYouMean, SuggestsOnlyPlausibleMisspellings) {
  const std::vector<std::string> keys{"shape.aspect_ratio", "shape.d_eq", "shape.kind"};
  EXPECT_EQ(nearest_name("shape.aspect_raito", keys), "shape.aspect_ratio");
  EXPECT_EQ(nearest_name("shape.deq", keys), "shape.d_eq");
  EXPECT_FALSE(nearest_name("shape.colour", keys).has_value());
}

}  // namespace
}  // namespace shapeflow

#include "lightlab/exponent_match.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

TEST(ExponentMatch, SlidesValues) {
  EXPECT_NEAR(matchedBlinnPhongExponent(1.0), 4.819, 5e-4);
  EXPECT_NEAR(matchedBlinnPhongExponent(8.0), 32.708, 5e-4);
  EXPECT_NEAR(matchedBlinnPhongExponent(32.0), 128.697, 5e-4);
}

}  // namespace
}  // namespace lightlab

#include "lightlab/image_comparison.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace lightlab {
namespace {

std::vector<std::uint8_t> grey(int width, int height, std::uint8_t value) {
  std::vector<std::uint8_t> image(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, value);
  for (std::size_t i = 3; i < image.size(); i += 4)
    image[i] = 255;
  return image;
}

TEST(ImageComparison, CountsPixelsWithinTheToleranceAndTheMeanAndWorstDifference) {
  auto a = grey(2, 2, 100);
  auto b = a;
  b[0 * 4 + 1] = 103;  // pixel 0: 3 off in green, within
  b[2 * 4 + 2] = 110;  // pixel 2: 10 off in blue, over
  b[3 * 4 + 3] = 0;    // pixel 3: alpha only, ignored
  const ImageComparison c = compareImages(a, b, 2, 2);
  EXPECT_EQ(c.pixels, 4u);
  EXPECT_EQ(c.within, 3u);
  EXPECT_EQ(c.worst, 10);
  EXPECT_DOUBLE_EQ(c.meanDifference, (3.0 + 10.0) / 4.0);
  EXPECT_DOUBLE_EQ(c.shareWithin(), 0.75);
  EXPECT_FALSE(c.allWithin());
  EXPECT_EQ(c.firstFailing, 2u);
}

TEST(ImageComparison, MaskLeavesOutPixelsAndEqualImagesScoreOne) {
  auto a = grey(2, 1, 50);
  auto b = grey(2, 1, 50);
  b[4] = 200;  // pixel 1 differs, but the mask leaves it out
  const std::vector<std::uint8_t> mask{1, 0};
  const ImageComparison c = compareImages(a, b, 2, 1, kImageTolerance, mask);
  EXPECT_EQ(c.pixels, 1u);
  EXPECT_TRUE(c.allWithin());
  EXPECT_DOUBLE_EQ(c.shareWithin(), 1.0);
  EXPECT_EQ(c.firstFailing, 2u);
}

TEST(ImageComparison, SizesThatDoNotMatchCompareNothing) {
  bool sizesMatch = true;
  const ImageComparison c = compareImages(grey(2, 2, 0), grey(2, 1, 0), 2, 2, kImageTolerance, {}, &sizesMatch);
  EXPECT_FALSE(sizesMatch);
  EXPECT_EQ(c.pixels, 0u);
}

}  // namespace
}  // namespace lightlab

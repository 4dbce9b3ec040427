#pragma once

// How close two RGBA8 images are, pixel by pixel: what a challenge's score
// (share of pixels within 3/255 of the target) and an exercise's grading
// (every counted pixel within 3/255 of the reference) are made of.

#include <cstddef>
#include <cstdint>
#include <span>

namespace lightlab {

/// The contract's tolerance for "the same image": 3/255 per channel.
inline constexpr int kImageTolerance = 3;

struct ImageComparison {
  std::size_t pixels = 0;        ///< pixels compared (those the mask counts)
  std::size_t within = 0;        ///< of those, pixels whose R, G and B all differ by at most the tolerance
  double meanDifference = 0.0;   ///< mean over compared pixels of the largest R/G/B difference, in 0..255
  int worst = 0;                 ///< the largest R/G/B difference of any compared pixel, 0..255
  std::size_t firstFailing = 0;  ///< index (y·width + x) of the first pixel over the tolerance; pixels if none

  /// within / pixels, 1 when nothing was compared.
  double shareWithin() const { return pixels == 0 ? 1.0 : static_cast<double>(within) / static_cast<double>(pixels); }
  bool allWithin() const { return within == pixels; }
};

/// Compares `a` and `b`, both width×height RGBA8 rows (alpha ignored).
/// `mask`, when not empty, holds width×height bytes and only pixels whose
/// byte is non-zero are compared (an exercise's interior pixels). Sizes that
/// do not match compare nothing: pixels is 0 and `sizesMatch` false.
ImageComparison compareImages(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b, int width, int height,
                              int tolerance = kImageTolerance, std::span<const std::uint8_t> mask = {},
                              bool* sizesMatch = nullptr);

}  // namespace lightlab

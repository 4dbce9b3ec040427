#include "lightlab/image_comparison.hpp"

#include <algorithm>
#include <cstdlib>

namespace lightlab {

ImageComparison compareImages(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b, int width, int height,
                              int tolerance, std::span<const std::uint8_t> mask, bool* sizesMatch) {
  ImageComparison result;
  const std::size_t count =
      width > 0 && height > 0 ? static_cast<std::size_t>(width) * static_cast<std::size_t>(height) : 0;
  const bool matches =
      count > 0 && a.size() == count * 4 && b.size() == count * 4 && (mask.empty() || mask.size() == count);
  if (sizesMatch != nullptr)
    *sizesMatch = matches;
  if (!matches)
    return result;
  double sum = 0.0;
  result.firstFailing = count;
  for (std::size_t i = 0; i < count; ++i) {
    if (!mask.empty() && mask[i] == 0)
      continue;
    int largest = 0;
    for (std::size_t c = 0; c < 3; ++c)
      largest = std::max(largest, std::abs(int{a[i * 4 + c]} - int{b[i * 4 + c]}));
    ++result.pixels;
    sum += largest;
    result.worst = std::max(result.worst, largest);
    if (largest <= tolerance) {
      ++result.within;
    } else if (result.firstFailing == count) {
      result.firstFailing = i;
    }
  }
  result.meanDifference = result.pixels == 0 ? 0.0 : sum / static_cast<double>(result.pixels);
  return result;
}

}  // namespace lightlab

#pragma once

// Offsets into the row-major grids the GL tests read: images (top row first)
// and the CPU reference's screen bins.

#include <cstddef>

namespace lightlab::testing {

/// Index of cell (x, y) in a row-major grid `width` cells wide. Widened before
/// multiplying, so large grids cannot overflow int.
constexpr std::size_t rowMajorIndex(int x, int y, int width) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
}

}  // namespace lightlab::testing

#pragma once

#include <cstdint>
#include <optional>

namespace lightlab::assets {

/// 64-bit unsigned arithmetic that reports overflow instead of wrapping.
/// Every size and offset taken from a model file goes through these before it
/// is compared with a buffer's length.
inline std::optional<std::uint64_t> checkedAdd(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) {
    return std::nullopt;
  }
  return r;
}

inline std::optional<std::uint64_t> checkedMul(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) {
    return std::nullopt;
  }
  return r;
}

/// [offset, offset + length) lies inside [0, size).
inline bool rangeFits(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  const auto end = checkedAdd(offset, length);
  return end && *end <= size;
}

}  // namespace lightlab::assets

#include "number_text.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace lightlab::number_text {

namespace {

#if !defined(__cpp_lib_to_chars)
// printf's %.Ng for the smallest N whose text reads back as `v`: 17
// significant digits always do for a double, 9 for a float. Scene files
// never call setlocale, so the decimal point is '.'.
template <typename Real>
std::string searchShortest(Real v, int maxDigits) {
  char buf[40];
  for (int digits = 1; digits <= maxDigits; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    const double back = std::strtod(buf, nullptr);
    if (static_cast<Real>(back) == v) {
      break;
    }
  }
  return buf;
}
#endif

}  // namespace

std::string shortest(double v) {
#if defined(__cpp_lib_to_chars)
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
#else
  return searchShortest(v, 17);
#endif
}

double shortestAsDouble(float v) {
#if defined(__cpp_lib_to_chars)
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  double d = 0.0;
  std::from_chars(buf, res.ptr, d);
  return d;
#else
  return std::strtod(searchShortest(v, 9).c_str(), nullptr);
#endif
}

}  // namespace lightlab::number_text

#pragma once

// Numbers as the panels and labels print them. printf keeps the sign of a
// value that rounds to zero ("%.3f" of -0.0 or -0.0004 is "-0.000"), which
// on a matrix reads as a real negative entry; every displayed number goes
// through this first. No GL, no ImGui.

#include <cstdio>

namespace lightlab {

/// `value` unchanged, or +0.0 when printing it with `decimals` digits after
/// the point ("%.*f") shows only zeros, so the text is "0.000", never
/// "-0.000". For "%g" formats use displayedG: %g prints small values in
/// exponent form, so only an exact -0.0 prints as "-0" there.
inline double displayed(double value, int decimals) {
  if (!(value < 0.0)) {
    return value == 0.0 ? 0.0 : value;  // also turns -0.0 into +0.0
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, -value);
  for (const char* c = text; *c; ++c) {
    if (*c != '0' && *c != '.') {
      return value;
    }
  }
  return 0.0;
}

/// The same for a float argument to printf (promoted to double).
inline double displayed(float value, int decimals) {
  return displayed(static_cast<double>(value), decimals);
}

/// +0.0 for -0.0, else `value`: for "%g" formats.
inline double displayedG(double value) {
  return value == 0.0 ? 0.0 : value;
}

}  // namespace lightlab

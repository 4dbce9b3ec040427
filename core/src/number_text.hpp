#pragma once

// Numbers as the shortest decimal text that reads back as the same value,
// so scene files say 0.2 rather than 0.20000000298023224. std::to_chars does
// this where the standard library has it for floating point (libstdc++ 11+);
// the browser build's libc++ 14 does not, and there a search over printf's
// precisions gives the same shortest round-trip.

#include <string>

namespace lightlab::number_text {

/// The shortest text that strtod reads back as `v`.
std::string shortest(double v);

/// The shortest decimal that reads back as the float `v`, as a double
/// (0.2f gives 0.2, not 0.20000000298023224).
double shortestAsDouble(float v);

}  // namespace lightlab::number_text

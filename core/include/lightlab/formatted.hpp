#pragma once

// printf into a std::string: the way a translated message is filled in.
// A message a translator reads whole has its arguments as conversions:
//   formatted(i18n::tr("Not exported to %s (nothing was written):%s"), path, why)
// never English pieces joined around them. i18n::tr() gives back the English
// whenever a translation's conversions differ from it, so a format that
// comes through tr() always matches the arguments the English takes.
// Header only; no GL, no ImGui.

#include <cstdarg>
#include <cstdio>
#include <string>

namespace lightlab {

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string
formatted(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text;
  if (length > 0) {
    text.resize(static_cast<std::size_t>(length));
    std::vsnprintf(text.data(), text.size() + 1, format, again);
  }
  va_end(again);
  return text;
}

}  // namespace lightlab

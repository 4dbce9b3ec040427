#include "ui/font_lookup.hpp"

namespace lightlab {

// The page has no fontconfig and ships no CJK font yet (issue 24: a subset
// of Noto Sans CJK, made at build time, is still to come): Chinese text on
// the page shows as "?" until it does.
std::optional<FontFace> fontFor(std::string_view, std::string_view) {
  return std::nullopt;
}

}  // namespace lightlab

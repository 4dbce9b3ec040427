#include "ui/font_lookup.hpp"

#include <system_error>

namespace lightlab {

// The page has no fontconfig: its one font beyond DejaVu Sans is the subset
// of Noto Sans CJK SC that the build cuts to the characters the Chinese
// catalog uses and embeds at this path (web/web.cmake,
// scripts/subset-cjk-font.py). A character it lacks shows as "?", and the
// ImGui layer says so once.
std::optional<FontFace> fontFor(std::string_view, std::string_view) {
#ifdef LIGHTLAB_WEB_CJK_FONT
  std::error_code ec;
  if (std::filesystem::exists(LIGHTLAB_WEB_CJK_FONT, ec)) {
    return FontFace{LIGHTLAB_WEB_CJK_FONT, 0};
  }
#endif
  return std::nullopt;
}

}  // namespace lightlab

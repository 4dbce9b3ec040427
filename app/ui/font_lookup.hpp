#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace lightlab {

/// A font file that has glyphs DejaVu Sans lacks, for a language's text
/// (Chinese: Noto Sans CJK SC, Debian's fonts-noto-cjk), and the face's index
/// in it (a .ttc holds several).
struct FontFace {
  std::filesystem::path file;
  int index = 0;
};

/// The system's font for every character of `text` (those DejaVu Sans
/// lacks), found through fontconfig (the
/// desktop), or the one the web page preloads; nullopt when there is none
/// (the characters then show as "?", and the caller says so once).
std::optional<FontFace> fontFor(std::string_view text, std::string_view language);

}  // namespace lightlab

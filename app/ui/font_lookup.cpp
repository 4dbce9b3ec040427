#include "ui/font_lookup.hpp"

#include <fontconfig/fontconfig.h>

#include <memory>
#include <string>

namespace lightlab {

std::optional<FontFace> fontFor(std::string_view text, std::string_view language) {
  if (!FcInit()) {
    return std::nullopt;
  }
  // The language's family first (a Simplified Chinese face for zh_CN, not
  // the Japanese one a .ttc lists first), then whatever covers the text.
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> pattern(FcPatternCreate(), FcPatternDestroy);
  std::string lang(language);
  for (char& c : lang) {
    c = c == '_' ? '-' : c;
  }
  FcPatternAddString(pattern.get(), FC_LANG, reinterpret_cast<const FcChar8*>(lang.c_str()));
  std::unique_ptr<FcCharSet, decltype(&FcCharSetDestroy)> wanted(FcCharSetCreate(), FcCharSetDestroy);
  for (std::size_t i = 0; i < text.size();) {
    FcChar32 c = 0;
    const int length =
        FcUtf8ToUcs4(reinterpret_cast<const FcChar8*>(text.data() + i), &c, static_cast<int>(text.size() - i));
    if (length <= 0) {
      break;
    }
    FcCharSetAddChar(wanted.get(), c);
    i += static_cast<std::size_t>(length);
  }
  FcPatternAddCharSet(pattern.get(), FC_CHARSET, wanted.get());
  FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> match(FcFontMatch(nullptr, pattern.get(), &result),
                                                                FcPatternDestroy);
  if (!match || result != FcResultMatch) {
    return std::nullopt;
  }
  FcCharSet* has = nullptr;
  FcChar8* file = nullptr;
  int index = 0;
  if (FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch ||
      FcPatternGetCharSet(match.get(), FC_CHARSET, 0, &has) != FcResultMatch ||
      FcCharSetSubtractCount(wanted.get(), has) != 0) {
    return std::nullopt;  // the best match still lacks some: no font has them all
  }
  FcPatternGetInteger(match.get(), FC_INDEX, 0, &index);
  return FontFace{reinterpret_cast<const char*>(file), index};
}

}  // namespace lightlab

#include "lightlab/text_translations.hpp"

#include "lightlab/translation.hpp"

#include <algorithm>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace lightlab {

namespace {

// The translations that files read so far gave their texts, by English text.
// A table of the process, as the catalogs are: the readers fill it, the
// panels read it; grading may read exercise files on several threads.
struct Remembered {
  std::mutex mutex;
  std::unordered_map<std::string, TextTranslations> texts;
};

Remembered& remembered() {
  static Remembered r;
  return r;
}

// The file's own text for the current language, or nullptr.
const std::string* ownFor(const TextTranslations& own) {
  const std::string& language = i18n::currentLanguage();
  if (language == "en" || own.empty()) {
    return nullptr;
  }
  if (const auto it = own.find(language); it != own.end()) {
    return &it->second;
  }
  const std::string part = language.substr(0, language.find('_'));
  if (const auto it = own.find(part); part != language && it != own.end()) {
    return &it->second;
  }
  return nullptr;
}

std::string fromCatalogs(std::string_view text) {
  const std::string english(text);
  return i18n::tr(english.c_str());
}

}  // namespace

std::span<const std::string> textLanguageCodes() {
  static const std::vector<std::string> codes = [] {
    std::vector<std::string> out = {"en"};
    std::vector<std::string> parts;
    for (const i18n::EmbeddedFile& f : i18n::shippedCatalogFiles()) {
      const std::string_view name = f.name;
      const std::string code(name.substr(0, name.rfind('.')));
      out.push_back(code);
      if (const std::size_t under = code.find('_'); under != std::string::npos) {
        parts.push_back(code.substr(0, under));
      }
    }
    for (const std::string& p : parts) {
      if (std::find(out.begin(), out.end(), p) == out.end()) {
        out.push_back(p);
      }
    }
    return out;
  }();
  return codes;
}

bool isTextLanguageCode(std::string_view code) {
  const std::span<const std::string> codes = textLanguageCodes();
  return std::find(codes.begin(), codes.end(), code) != codes.end();
}

std::string shownText(std::string_view text, const TextTranslations& own) {
  if (const std::string* t = ownFor(own)) {
    return *t;
  }
  return fromCatalogs(text);
}

std::string shownText(std::string_view text) {
  {
    Remembered& r = remembered();
    const std::lock_guard lock(r.mutex);
    if (const auto it = r.texts.find(std::string(text)); it != r.texts.end()) {
      if (const std::string* t = ownFor(it->second)) {
        return *t;
      }
    }
  }
  return fromCatalogs(text);
}

void rememberTranslations(std::string_view text, const TextTranslations& own) {
  if (own.empty()) {
    return;
  }
  Remembered& r = remembered();
  const std::lock_guard lock(r.mutex);
  r.texts[std::string(text)] = own;
}

}  // namespace lightlab

#include "ui/translated_label.hpp"

#include "lightlab/translation.hpp"

#include <string>
#include <string_view>
#include <unordered_map>

namespace lightlab {

const char* trLabel(const char* english) {
  // Made once a language, keyed by the literal's address (labels are
  // drawn every frame: no string is built after the first).
  static int generation = -1;
  static std::unordered_map<const char*, std::string> made;
  if (generation != i18n::languageGeneration()) {
    generation = i18n::languageGeneration();
    made.clear();
  }
  auto [it, fresh] = made.try_emplace(english);
  if (fresh) {
    const std::string_view id(english);
    std::string_view shown(i18n::tr(english));
    // The translation's own "##id" (the English's, kept) is not shown: the English's whole label is the ID.
    shown = shown.substr(0, shown.find("##"));
    const std::size_t ownId = id.find("###");
    it->second = std::string(shown) +
                 (ownId == std::string_view::npos ? "###" + std::string(id) : std::string(id.substr(ownId)));
  }
  return it->second.c_str();
}

}  // namespace lightlab

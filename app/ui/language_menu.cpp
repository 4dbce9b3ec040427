#include "ui/language_menu.hpp"

#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

namespace lightlab {

bool languageMenu(std::string* language, bool inBrowser) {
  const std::string before = *language;
  if (widgets::beginMenu(trLabel("Language"))) {
    if (widgets::menuItem(inBrowser ? trLabel("As the browser") : trLabel("As the system"), nullptr,
                          language->empty())) {
      language->clear();
    }
    for (const i18n::Language& l : i18n::languages()) {
      // Each in its own name (a student who cannot read the current one finds theirs);
      // the ID is the code, the same in every language.
      const std::string label = l.name + "###language-" + l.code;
      if (widgets::menuItem(label.c_str(), nullptr, *language == l.code)) {
        *language = l.code;
      }
    }
    widgets::endMenu();
  }
  return *language != before;
}

}  // namespace lightlab

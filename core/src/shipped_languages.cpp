#include "lightlab/translation.hpp"

namespace lightlab::i18n {

std::vector<std::string> useShippedLanguages() {
  std::vector<std::string> problems;
  std::vector<Language> shipped;
  for (const EmbeddedFile& f : shippedCatalogFiles()) {
    const PoParse parsed = parsePo(f.contents);
    if (!parsed.file) {
      problems.push_back("po/" + std::string(f.name) + ":" + std::to_string(parsed.error->line) + ": " +
                         parsed.error->message);
      continue;
    }
    std::string code(f.name.substr(0, f.name.rfind('.')));
    const auto name = parsed.file->header.find("X-Language-Name");
    shipped.push_back({code, name == parsed.file->header.end() ? code : name->second, Catalog::fromPo(*parsed.file)});
  }
  // The pseudo-locale last: a tool for testing layouts, not a language.
  shipped.push_back({"pseudo", "Pseudo (+40 %, accents)", Catalog::pseudo()});
  setLanguages(std::move(shipped));
  return problems;
}

}  // namespace lightlab::i18n

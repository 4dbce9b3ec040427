// Every shipped catalog (po/*.po) is whole: each message of the template
// translated, none fuzzy, the same printf conversions and ImGui "##id" as
// the English, and the embedded copy the program reads is the same file.

#include "lightlab/translation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lightlab::i18n {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

PoFile parsed(const fs::path& path) {
  const PoParse p = parsePo(readFile(path));
  if (!p.file) {
    ADD_FAILURE() << path << ":" << p.error->line << ": " << p.error->message;
    return {};
  }
  return *p.file;
}

std::string idPart(const std::string& s) {
  const std::size_t at = s.find("##");
  return at == std::string::npos ? std::string() : s.substr(at);
}

TEST(ShippedCatalogs, EachHasEveryMessageTranslatedWithItsPlaceholdersAndNoneFuzzy) {
  const PoFile pot = parsed(fs::path(LIGHTLAB_PO_DIR) / "lightlab.pot");
  ASSERT_GT(pot.entries.size(), 50u) << "the template holds the messages";
  int catalogs = 0;
  for (const EmbeddedFile& shipped : shippedCatalogFiles()) {
    ++catalogs;
    const fs::path path = fs::path(LIGHTLAB_PO_DIR) / std::string(shipped.name);
    EXPECT_EQ(readFile(path), shipped.contents) << path << ": the program embeds another copy (rebuild)";
    const PoFile po = parsed(path);
    EXPECT_FALSE(po.header.contains("X-Language-Name") && po.header.at("X-Language-Name").empty());
    EXPECT_TRUE(po.header.contains("X-Language-Name")) << path << ": no X-Language-Name for View > Language";
    for (const PoEntry& english : pot.entries) {
      if (english.id.empty()) {
        continue;
      }
      const PoEntry* found = nullptr;
      for (const PoEntry& e : po.entries) {
        if (e.id == english.id && e.context == english.context) {
          found = &e;
        }
      }
      if (!found) {
        ADD_FAILURE() << path << ": no entry for \"" << english.id << "\" (run scripts/update-translations.sh)";
        continue;
      }
      EXPECT_FALSE(found->fuzzy) << path << ":" << found->line << ": fuzzy";
      ASSERT_FALSE(found->translations.empty()) << path << ":" << found->line;
      for (std::size_t i = 0; i < found->translations.size(); ++i) {
        const std::string& t = found->translations[i];
        EXPECT_FALSE(t.empty()) << path << ":" << found->line << ": \"" << english.id << "\" is not translated";
        const std::string& source = english.idPlural.empty() || i == 0 ? english.id : english.idPlural;
        EXPECT_EQ(printfPlaceholders(t), printfPlaceholders(source))
            << path << ":" << found->line << ": \"" << t << "\" changes the conversions of \"" << source << "\"";
        EXPECT_EQ(idPart(t), idPart(english.id)) << path << ":" << found->line << ": the ImGui ID must stay";
      }
    }
    int rejected = 0;
    const Catalog c = Catalog::fromPo(po, &rejected);
    EXPECT_EQ(rejected, 0) << path;
  }
  EXPECT_GE(catalogs, 3) << "Spanish, German and Simplified Chinese";
}

TEST(ShippedCatalogs, AreRegisteredWithTheirOwnNamesAndThePseudoLocale) {
  const auto problems = useShippedLanguages();
  EXPECT_TRUE(problems.empty()) << problems.front();
  std::vector<std::string> names;
  for (const Language& l : languages()) {
    names.push_back(l.code + " " + l.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"en English", "es Español", "de Deutsch", "zh_CN 简体中文",
                                             "pseudo Pseudo (+40 %, accents)"}));
  ASSERT_TRUE(useLanguage("de"));
  EXPECT_STREQ(tr("Lighting model"), "Beleuchtungsmodell");
  ASSERT_TRUE(useLanguage("zh_CN"));
  EXPECT_STREQ(trn("%zu of %zu light", "%zu of %zu lights", 8), "%zu / %zu 个光源");
  useLanguage("en");
}

}  // namespace
}  // namespace lightlab::i18n

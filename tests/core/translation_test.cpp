#include "lightlab/translation.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lightlab::i18n {
namespace {

constexpr const char* kSpanish = R"PO(# A header comment.
msgid ""
msgstr ""
"Language: es\n"
"Plural-Forms: nplurals=2; plural=(n != 1);\n"

#: app/ui/scene_panels.cpp:10
msgid "Add light"
msgstr "Añadir luz"

#, c-format
msgid "Light %d: %s"
msgstr "Luz %d: %s"

#, c-format
msgid "%d of %d lights"
msgstr "%d luz de %d"

#, fuzzy
msgid "Remove"
msgstr "Quitar"

msgid "Untranslated"
msgstr ""

#, c-format
msgid "α %.1f"
msgstr "α %d"

msgctxt "menu"
msgid "View"
msgstr "Ver"

msgid "A long "
"line"
msgstr "Una línea "
"larga\n"

#, c-format
msgid "%d light"
msgid_plural "%d lights"
msgstr[0] "%d luz"
msgstr[1] "%d luces"

#~ msgid "Gone"
#~ msgstr "Ido"
)PO";

Catalog spanish(int* rejected = nullptr) {
  const PoParse parsed = parsePo(kSpanish);
  EXPECT_FALSE(parsed.error) << parsed.error->line << ": " << parsed.error->message;
  return Catalog::fromPo(*parsed.file, rejected);
}

TEST(Po, ReadsEntriesFlagsContextsContinuationsAndTheHeader) {
  const PoParse parsed = parsePo(kSpanish);
  ASSERT_TRUE(parsed.file);
  const PoFile& f = *parsed.file;
  ASSERT_EQ(f.entries.size(), 10u);  // the header and nine messages; the obsolete one left out
  EXPECT_EQ(f.header.at("Language"), "es");
  EXPECT_EQ(f.entries[1].id, "Add light");
  EXPECT_EQ(f.entries[1].line, 8);
  EXPECT_TRUE(f.entries[2].cFormat);
  EXPECT_TRUE(f.entries[4].fuzzy);
  EXPECT_EQ(f.entries[7].context, "menu");
  EXPECT_EQ(f.entries[8].id, "A long line");
  EXPECT_EQ(f.entries[8].translations.front(), "Una línea larga\n");
  EXPECT_EQ(f.entries[9].idPlural, "%d lights");
  EXPECT_EQ(f.entries[9].translations.size(), 2u);
}

TEST(Po, AnErrorNamesItsLineAndWhatWasExpected) {
  const struct {
    const char* text;
    int line;
    const char* says;
  } cases[] = {
      {"msgid \"a\"\nmsgstr \"b\n", 2, "double quotes"},
      {"msgid \"a\"\nmsgid \"b\"\nmsgstr \"\"\n", 2, "without its msgstr"},
      {"\"orphan\"\n", 1, "continues nothing"},
      {"msgid \"a\"\nmsgtxt \"b\"\n", 2, "unknown keyword"},
      {"msgid \"a\\q\"\nmsgstr \"\"\n", 1, "unknown escape"},
      {"msgid \"a\"\nmsgid_plural \"b\"\nmsgstr[1] \"c\"\n", 3, "out of order"},
      {"msgstr \"b\"\n", 1, "without its msgid"},
  };
  for (const auto& c : cases) {
    const PoParse parsed = parsePo(c.text);
    ASSERT_TRUE(parsed.error) << c.text;
    EXPECT_EQ(parsed.error->line, c.line) << c.text;
    EXPECT_NE(parsed.error->message.find(c.says), std::string::npos) << parsed.error->message;
  }
}

TEST(Catalog, UsesTranslatedEntriesAndLeavesOutFuzzyEmptyAndMismatchedPlaceholders) {
  int rejected = 0;
  const Catalog c = spanish(&rejected);
  EXPECT_EQ(rejected, 3);  // "Remove" (fuzzy), "Untranslated" (empty), "α %.1f" (its %.1f became %d)
  ASSERT_TRUE(c.find("", "Add light"));
  EXPECT_EQ(*c.find("", "Add light"), "Añadir luz");
  EXPECT_EQ(c.find("", "Remove"), nullptr);
  EXPECT_EQ(c.find("", "Untranslated"), nullptr);
  EXPECT_EQ(c.find("", "α %.1f"), nullptr);
  EXPECT_EQ(c.find("", "View"), nullptr) << "only in its context";
  EXPECT_EQ(*c.find("menu", "View"), "Ver");
  EXPECT_EQ(*c.findPlural("%d light", "%d lights", 1), "%d luz");
  EXPECT_EQ(*c.findPlural("%d light", "%d lights", 3), "%d luces");
}

TEST(Placeholders, AreTheConversionsInOrder) {
  EXPECT_EQ(printfPlaceholders("Light %d: %s at %.2f%%"), (std::vector<std::string>{"%d", "%s", "%.2f"}));
  EXPECT_EQ(printfPlaceholders("100%% sure"), std::vector<std::string>{});
  EXPECT_EQ(printfPlaceholders("%-8s|%5.1f|%ld"), (std::vector<std::string>{"%-8s", "%5.1f", "%ld"}));
}

TEST(Pseudo, IsFortyPercentLongerAccentedAndKeepsConversionsNewlinesAndImGuiIds) {
  const std::string p = pseudoTranslate("Add light");
  EXPECT_EQ(p.front(), '[');
  EXPECT_NE(p.find("Ádd"), std::string::npos);
  EXPECT_NE(p.find("líght"), std::string::npos);
  EXPECT_NE(p.find(" ~~~]"), std::string::npos) << p;  // 9 characters: 4 more
  EXPECT_EQ(printfPlaceholders(pseudoTranslate("Light %d: %.2f%%")), (std::vector<std::string>{"%d", "%.2f"}));
  EXPECT_NE(pseudoTranslate("one\ntwo").find('\n'), std::string::npos);
  const std::string labelled = pseudoTranslate("Position##light3");
  EXPECT_TRUE(labelled.ends_with("]##light3")) << labelled;
}

class LanguageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<Language> ls;
    ls.push_back({"es", "Español", spanish()});
    ls.push_back({"zh_CN", "简体中文", Catalog()});
    ls.push_back({"pseudo", "Pseudo", Catalog::pseudo()});
    setLanguages(std::move(ls));
  }
  void TearDown() override { setLanguages({}); }
};

TEST_F(LanguageTest, TrFallsBackToTheEnglishMessageByMessage) {
  EXPECT_STREQ(tr("Add light"), "Add light");
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_STREQ(tr("Add light"), "Añadir luz");
  EXPECT_STREQ(tr("Remove"), "Remove") << "a fuzzy entry is not used";
  EXPECT_STREQ(tr("Not in the catalog"), "Not in the catalog");
  EXPECT_STREQ(trc("menu", "View"), "Ver");
  EXPECT_STREQ(trn("%d light", "%d lights", 2), "%d luces");
  EXPECT_STREQ(tr(""), "");
  const int before = languageGeneration();
  EXPECT_FALSE(useLanguage("fr"));
  EXPECT_EQ(currentLanguage(), "es") << "an unknown code changes nothing";
  ASSERT_TRUE(useLanguage("pseudo"));
  EXPECT_NE(languageGeneration(), before);
  EXPECT_STREQ(trn("%d light", "%d lights", 2), pseudoTranslate("%d lights").c_str());
  ASSERT_TRUE(useLanguage("en"));
  EXPECT_STREQ(trn("%d light", "%d lights", 1), "%d light");
}

TEST_F(LanguageTest, ChoosesFromWhatTheUserAskedForInOrder) {
  auto choose = [](std::vector<std::string> wanted) { return chooseLanguage(wanted); };
  EXPECT_EQ(choose({"es_ES.UTF-8"}), "es");
  EXPECT_EQ(choose({"fr_FR", "es-MX"}), "es");
  EXPECT_EQ(choose({"zh-CN"}), "zh_CN");
  EXPECT_EQ(choose({"zh-Hans-CN"}), "zh_CN");
  EXPECT_EQ(choose({"zh"}), "zh_CN");
  EXPECT_EQ(choose({"C", "POSIX"}), "en");
  EXPECT_EQ(choose({"fr"}), "en");
  EXPECT_EQ(choose({}), "en");
  EXPECT_EQ(choose({"en_GB", "es"}), "en") << "English asked first";
}

}  // namespace
}  // namespace lightlab::i18n

// The built-ins' texts are messages of the catalogs: every title, note,
// task, case name, hint and parameter label of the built-in lessons,
// challenges and exercises, and every built-in scene's name and
// description, is in po/lightlab.pot (scripts/extract-builtin-texts.py reads
// them from the JSON, where xgettext sees nothing), so a new text is
// extracted or this fails; and each is shown translated once a language is
// in use (ShippedCatalogs checks that every message is translated).

#include "lightlab/builtin_challenges.hpp"
#include "lightlab/builtin_exercises.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

std::set<std::string> templateMessages() {
  std::ifstream in(fs::path(LIGHTLAB_PO_DIR) / "lightlab.pot", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const i18n::PoParse p = i18n::parsePo(s.str());
  std::set<std::string> ids;
  if (!p.file) {
    ADD_FAILURE() << "po/lightlab.pot:" << p.error->line << ": " << p.error->message;
    return ids;
  }
  for (const i18n::PoEntry& e : p.file->entries) {
    if (e.context.empty()) {
      ids.insert(e.id);
    }
  }
  return ids;
}

// Where each text is, and the text.
std::vector<std::pair<std::string, std::string>> builtinTexts() {
  std::vector<std::pair<std::string, std::string>> out;
  auto lesson = [&out](const std::string& id, const Lesson& l) {
    out.emplace_back(id + ": title", l.title);
    for (std::size_t i = 0; i < l.steps.size(); ++i) {
      const LessonStep& s = l.steps[i];
      const std::string at = id + ": steps[" + std::to_string(i) + "].";
      out.emplace_back(at + "title", s.title);
      out.emplace_back(at + "notes", s.notes);
      if (s.challenge) {
        for (std::size_t j = 0; j < s.challenge->parameters.size(); ++j) {
          out.emplace_back(at + "challenge.parameters[" + std::to_string(j) + "].label",
                           s.challenge->parameters[j].label);
        }
      }
    }
  };
  for (const BuiltinLesson& b : builtinLessons()) {
    out.emplace_back(std::string(b.id) + " (menu)", std::string(b.title));
    lesson(std::string(b.id), b.lesson);
  }
  for (const BuiltinChallenge& b : builtinChallenges()) {
    out.emplace_back(std::string(b.id) + " (menu)", std::string(b.title));
    lesson(std::string(b.id), b.lesson);
  }
  for (const BuiltinExercise& b : builtinExercises()) {
    const Exercise& e = b.exercise;
    out.emplace_back(e.id + ": title", e.title);
    out.emplace_back(e.id + ": task", e.task);
    for (std::size_t i = 0; i < e.cases.size(); ++i) {
      out.emplace_back(e.id + ": cases[" + std::to_string(i) + "].name", e.cases[i].name);
      out.emplace_back(e.id + ": cases[" + std::to_string(i) + "].hint", e.cases[i].hint);
    }
  }
  for (const BuiltinScene& b : builtinScenes()) {
    out.emplace_back(std::string(b.id) + " (title)", std::string(b.title));
    out.emplace_back(std::string(b.id) + " (description)", std::string(b.description));
  }
  return out;
}

TEST(BuiltinTexts, EveryTextIsAMessageOfTheTemplate) {
  const std::set<std::string> messages = templateMessages();
  ASSERT_FALSE(messages.empty());
  const auto texts = builtinTexts();
  ASSERT_GT(texts.size(), 80u);
  for (const auto& [where, text] : texts) {
    if (!text.empty()) {
      EXPECT_TRUE(messages.contains(text)) << where << " is not in po/lightlab.pot (run "
                                           << "scripts/update-translations.sh): \"" << text << "\"";
    }
  }
}

TEST(BuiltinTexts, AreShownInEachShippedLanguage) {
  ASSERT_TRUE(i18n::useShippedLanguages().empty());
  for (const i18n::Language& l : i18n::languages()) {
    if (l.code == "en" || l.code == "pseudo") {
      continue;
    }
    ASSERT_TRUE(i18n::useLanguage(l.code));
    for (const auto& [where, text] : builtinTexts()) {
      // The slides' formulas alone would read the same in every language: none is a whole text.
      if (!text.empty()) {
        EXPECT_NE(shownText(text, {}), text) << l.code << ": " << where << " is shown in English";
      }
    }
  }
  i18n::useLanguage("en");
}

}  // namespace
}  // namespace lightlab

// A lesson's, exercise's or challenge's text in the reader's language: the
// file's own translations ({"en": "…", "es": "…"}), then the catalogs'.
#include "lightlab/text_translations.hpp"

#include "lightlab/exercise.hpp"
#include "lightlab/lesson.hpp"
#include "lightlab/translation.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lightlab {
namespace {

using namespace i18n;

// A catalog that translates one text a file gives in English only.
constexpr std::string_view kSpanish = R"po(msgid ""
msgstr ""
"Language: es\n"
"Content-Type: text/plain; charset=UTF-8\n"

msgid "A text in the catalog"
msgstr "Un texto del catálogo"
)po";

class TextTranslationsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<Language> ls;
    ls.push_back({"es", "Español", Catalog::fromPo(*parsePo(kSpanish).file)});
    ls.push_back({"de", "Deutsch", Catalog()});
    ls.push_back({"zh_CN", "简体中文", Catalog()});
    ls.push_back({"pseudo", "Pseudo", Catalog::pseudo()});
    setLanguages(std::move(ls));
  }
  void TearDown() override {
    useLanguage("en");
    setLanguages({});
  }
};

// "keyPath: message" of every error.
std::vector<std::string> problems(const std::vector<SceneError>& errors) {
  std::vector<std::string> out;
  for (const SceneError& e : errors) {
    out.push_back(e.keyPath + ": " + e.message);
  }
  return out;
}

std::string lessonWithNotes(std::string_view notes) {
  return R"({"version": 1, "title": "T", "steps": [{"title": "S", "scene": "builtin:default", "notes": )" +
         std::string(notes) + "}]}";
}

TEST_F(TextTranslationsTest, TheCodesAreEnglishTheShippedCatalogsAndTheirLanguageParts) {
  const std::span<const std::string> codes = textLanguageCodes();
  ASSERT_FALSE(codes.empty());
  EXPECT_EQ(codes.front(), "en");
  for (const char* code : {"es", "de", "zh_CN", "zh"}) {
    EXPECT_TRUE(isTextLanguageCode(code)) << code;
  }
  EXPECT_FALSE(isTextLanguageCode("fr"));
  EXPECT_FALSE(isTextLanguageCode("pseudo"));
  EXPECT_FALSE(isTextLanguageCode("ES"));
}

TEST_F(TextTranslationsTest, AFileOwnTranslationThenItsLanguagePartThenTheCatalogThenEnglish) {
  const TextTranslations own = {{"es", "Las notas"}, {"zh", "笔记"}};
  EXPECT_EQ(shownText("The notes", own), "The notes");
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_EQ(shownText("The notes", own), "Las notas");
  ASSERT_TRUE(useLanguage("zh_CN"));
  EXPECT_EQ(shownText("The notes", own), "笔记") << "zh_CN falls back to the file's zh";
  ASSERT_TRUE(useLanguage("de"));
  EXPECT_EQ(shownText("The notes", own), "The notes") << "no German: the English";
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_EQ(shownText("A text in the catalog", {}), "Un texto del catálogo") << "a built-in's route: the catalog";
  EXPECT_EQ(shownText("A text in the catalog", {{"es", "El del archivo"}}), "El del archivo")
      << "the file's own comes before the catalog's";
  ASSERT_TRUE(useLanguage("pseudo"));
  EXPECT_EQ(shownText("The notes", own), pseudoTranslate("The notes"));
}

TEST_F(TextTranslationsTest, LessonNotesAndTitlesMayBeObjectsOfLanguages) {
  const LessonParseResult r = parseLesson(R"({"version": 1, "title": {"en": "Lighting", "de": "Beleuchtung"},
    "steps": [{"title": {"en": "The halfway vector", "es": "El vector intermedio"}, "scene": "builtin:default",
               "notes": {"en": "h is halfway between l and v.", "es": "h está a medio camino entre l y v.",
                         "zh_CN": "h 位于 l 与 v 的中间。"}}]})",
                                          "lesson.json", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  const Lesson& l = *r.lesson;
  const LessonStep& s = l.steps[0];
  EXPECT_EQ(l.title, "Lighting") << "the field's value is the English";
  EXPECT_EQ(s.notes, "h is halfway between l and v.");
  EXPECT_EQ(s.notesTranslations.at("zh_CN"), "h 位于 l 与 v 的中间。");
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_EQ(shownText(s.title, s.titleTranslations), "El vector intermedio");
  EXPECT_EQ(shownText(s.notes, s.notesTranslations), "h está a medio camino entre l y v.");
  EXPECT_EQ(shownText(l.title, l.titleTranslations), "Lighting") << "no Spanish title: the English";
  EXPECT_EQ(shownText(s.notes), "h está a medio camino entre l y v.") << "remembered for the panels";
  ASSERT_TRUE(useLanguage("de"));
  EXPECT_EQ(shownText(l.title, l.titleTranslations), "Beleuchtung");
  EXPECT_EQ(shownText(s.notes), s.notes);

  // Written back as read: saving a lesson keeps its translations.
  const LessonParseResult again = parseLesson(lessonToJson(l), "again.json", {});
  ASSERT_TRUE(again.ok()) << again.describe();
  EXPECT_EQ(*again.lesson, l);
}

TEST_F(TextTranslationsTest, AnUnknownCodeAValueNotAStringAndNoEnglishAreErrorsAtTheirKeyPaths) {
  LessonParseResult r = parseLesson(lessonWithNotes(R"({"en": "Notes", "fr": "Les notes"})"), "lesson.json", {});
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(r.errors[0].source, "lesson.json");
  EXPECT_EQ(problems(r.errors)[0],
            R"(steps[0].notes.fr: unknown language code (expected one of "en", "es", "de", "zh_CN", "zh"))");

  r = parseLesson(lessonWithNotes(R"({"en": "Notes", "es": 3})"), "lesson.json", {});
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(problems(r.errors)[0], R"(steps[0].notes.es: expected the text in "es" (a string), got a number)");

  r = parseLesson(lessonWithNotes(R"({"es": "Las notas"})"), "lesson.json", {});
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(problems(r.errors)[0],
            "steps[0].notes.en: expected the English text (\"en\": a string): it is shown "
            "in every language the object leaves out");

  r = parseLesson(lessonWithNotes("[\"Notes\"]"), "lesson.json", {});
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(problems(r.errors)[0],
            R"(steps[0].notes: expected a string, or an object of languages ({"en": "…", "es": "…"}), got an array)");
}

TEST_F(TextTranslationsTest, AChallengeLabelMayBeAnObjectOfLanguages) {
  const LessonParseResult r = parseLesson(R"json({"version": 1, "steps": [{"kind": "challenge", "title": "Find α",
    "scene": "builtin:default", "challenge": {"parameters": [{"path": "objects[0].material.shininess",
      "label": {"en": "α (shininess)", "es": "α (brillo)"}, "hidden": 90}]}}]})json",
                                          "challenge.json", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  const ChallengeParameter& p = r.lesson->steps[0].challenge->parameters[0];
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_EQ(shownText(p.label, p.labelTranslations), "α (brillo)");
  const LessonParseResult again = parseLesson(lessonToJson(*r.lesson), "again.json", {});
  ASSERT_TRUE(again.ok()) << again.describe();
  EXPECT_EQ(again.lesson->steps[0].challenge->parameters[0].labelTranslations, p.labelTranslations);
}

constexpr std::string_view kExercise = R"({
  "version": 1, "id": "exercise-x", "replaces": "specularTerm",
  "title": {"en": "The Phong specular term", "de": "Der Phong-Glanzterm"},
  "task": {"en": "Write it.", "es": "Escríbelo."},
  "stub": "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;\n}\n",
  "cases": [{"name": {"en": "close up", "zh_CN": "近景"}, "scene": "builtin:default", "hint": HINT}]
})";

std::string exercise(std::string_view hint) {
  std::string text(kExercise);
  text.replace(text.find("HINT"), 4, hint);
  return text;
}

TEST_F(TextTranslationsTest, AnExerciseTitleTaskCaseNameAndHintMayBeObjectsOfLanguages) {
  const ExerciseParseResult r =
      parseExercise(exercise(R"({"en": "clamp it", "es": "recórtalo"})"), "exercise.json", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  const Exercise& ex = *r.exercise;
  EXPECT_EQ(ex.task, "Write it.");
  ASSERT_TRUE(useLanguage("es"));
  EXPECT_EQ(shownText(ex.task, ex.taskTranslations), "Escríbelo.");
  EXPECT_EQ(shownText(ex.cases[0].hint, ex.cases[0].hintTranslations), "recórtalo");
  EXPECT_EQ(shownText(ex.title, ex.titleTranslations), "The Phong specular term");
  ASSERT_TRUE(useLanguage("zh_CN"));
  EXPECT_EQ(shownText(ex.cases[0].name, ex.cases[0].nameTranslations), "近景");
  EXPECT_EQ(shownText(ex.cases[0].name), "近景") << "remembered for the panels";
}

TEST_F(TextTranslationsTest, AnExerciseTextErrorNamesTheFileAndTheKeyPath) {
  ExerciseParseResult r = parseExercise(exercise(R"({"en": "clamp it", "it": "taglialo"})"), "exercise.json", {});
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(r.errors[0].source, "exercise.json");
  EXPECT_EQ(problems(r.errors)[0],
            R"(cases[0].hint.it: unknown language code (expected one of "en", "es", "de", "zh_CN", "zh"))");

  r = parseExercise(exercise(R"({"en": "", "es": "recórtalo"})"), "exercise.json", {});
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(problems(r.errors)[0],
            "cases[0].hint.en: expected what a student can act on when the case fails "
            "(\"en\": a string that is not empty), got an empty string");

  r = parseExercise(exercise(R"({"en": "clamp it", "de": null})"), "exercise.json", {});
  ASSERT_EQ(r.errors.size(), 1u) << r.describe();
  EXPECT_EQ(problems(r.errors)[0], R"(cases[0].hint.de: expected the text in "de" (a string), got null)");
}

}  // namespace
}  // namespace lightlab

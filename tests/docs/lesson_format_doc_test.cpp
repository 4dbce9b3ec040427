// docs/lesson-format.md against the code: its example is a valid lesson,
// and its table of tools lists exactly the keys the reader takes, each
// with the default it really has.

#include "lightlab/builtin_challenges.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/lesson.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::lesson_format_doc_tests {
namespace {

std::string readDoc(const char* name) {
  std::ifstream in(std::string(LIGHTLAB_DOCS_DIR) + "/" + name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string firstJsonBlock(const std::string& doc) {
  const std::size_t open = doc.find("```json\n");
  if (open == std::string::npos) {
    return {};
  }
  const std::size_t start = open + 8;
  const std::size_t close = doc.find("\n```", start);
  return close == std::string::npos ? std::string() : doc.substr(start, close - start + 1);
}

TEST(LessonFormatDoc, ExampleIsAValidLesson) {
  const std::string doc = readDoc("lesson-format.md");
  ASSERT_FALSE(doc.empty()) << "cannot read docs/lesson-format.md";
  const std::string example = firstJsonBlock(doc);
  ASSERT_TRUE(looksLikeLesson(example));
  // The scene file the example names, beside it.
  const auto folder = std::filesystem::temp_directory_path() / "lightlab-lesson-doc";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "my-scene.json") << R"({"objects": [{"mesh": "sphere"}]})";
  const LessonParseResult r = parseLesson(example, "docs/lesson-format.md", folder);
  std::filesystem::remove_all(folder);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.lesson->steps.size(), 4u);
}

// Rows of the "## Tools" table: | `key` | values | default | notes |
TEST(LessonFormatDoc, ToolsTableIsTheReadersKeysAndDefaults) {
  const std::string doc = readDoc("lesson-format.md");
  const std::size_t from = doc.find("## Tools");
  const std::size_t to = doc.find("\n## ", from + 1);
  ASSERT_NE(from, std::string::npos);
  std::istringstream table(doc.substr(from, to - from));
  const std::regex row(R"(^\| `([a-z_]+)`(?:, `([a-z_]+)`)? \| [^|]*\| ([^|]+) \|)");
  int keys = 0;
  for (std::string line; std::getline(table, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) {
      continue;
    }
    keys += m[2].matched ? 2 : 1;
    std::string value = m[3].str();
    value = value.substr(0, value.find_last_not_of(' ') + 1);
    if (value == "none") {
      continue;  // an optional value: absent by default
    }
    if (value.front() == '`') {
      value = value.substr(1, value.size() - 2);
    }
    for (int key : {1, 2}) {
      if (!m[key].matched) {
        continue;
      }
      const std::string lesson = R"({"steps": [{"title": "t", "scene": "builtin:default", "tools": {")" + m[key].str() +
                                 "\": " + value + "}}]}";
      const LessonParseResult r = parseLesson(lesson, "table", {});
      ASSERT_TRUE(r.ok()) << line << "\n" << r.describe();
      EXPECT_EQ(r.lesson->steps[0].tools, LessonTools{}) << "the documented default is not the default: " << line;
    }
  }
  // Every key the reader takes is in the table (its list in core/src/lesson.cpp: 12).
  EXPECT_EQ(keys, 12);
}

TEST(LessonFormatDoc, ChallengeExampleIsAValidLessonWithChallengeAndExerciseSteps) {
  const std::string doc = readDoc("lesson-format.md");
  const std::size_t from = doc.find("## Challenges");
  ASSERT_NE(from, std::string::npos);
  const std::string example = firstJsonBlock(doc.substr(from));
  const LessonParseResult r = parseLesson(example, "docs/lesson-format.md", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  ASSERT_EQ(r.lesson->steps.size(), 3u);
  EXPECT_EQ(r.lesson->steps[0].kind, "challenge");
  ASSERT_TRUE(r.lesson->steps[0].challenge);
  EXPECT_EQ(r.lesson->steps[0].challenge->parameters.size(), 2u);
  EXPECT_EQ(r.lesson->steps[1].challenge->targetSet.size(), 2u);
  EXPECT_EQ(r.lesson->steps[2].kind, "exercise");
  EXPECT_EQ(r.lesson->steps[2].exerciseRef, "builtin:exercise-phong-specular");
}

// "Texts in several languages": its step is valid, gives each language
// its text, and the errors the section quotes are the reader's, word for word.
TEST(LessonFormatDoc, TextsInSeveralLanguagesExampleAndErrorsAreTheReaders) {
  const std::string doc = readDoc("lesson-format.md");
  const std::size_t from = doc.find("## Texts in several languages");
  ASSERT_NE(from, std::string::npos);
  const std::string step = firstJsonBlock(doc.substr(from));
  const LessonParseResult r = parseLesson(R"({"steps": [)" + step + "]}", "docs/lesson-format.md", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  const LessonStep& s = r.lesson->steps[0];
  EXPECT_EQ(s.title, "The halfway vector");
  EXPECT_EQ(s.titleTranslations.at("es"), "El vector intermedio");
  EXPECT_EQ(s.notesTranslations.at("zh_CN"), "h 位于 l 与 v 的中间。");
  auto quoted = [&doc](const std::string& text) {
    std::string flat;  // the doc wraps its lines and indents them
    for (const char c : doc) {
      const bool space = c == '\n' || c == ' ';
      if (!space || (!flat.empty() && flat.back() != ' ')) {
        flat += space ? ' ' : c;
      }
    }
    return flat.find(text) != std::string::npos;
  };
  const std::string twoSteps =
      R"({"title": "A", "scene": "builtin:default"}, {"title": "B", "scene": "builtin:default"}, )";
  for (const char* notes : {R"({"en": "N", "fr": "N"})", R"({"en": "N", "es": 3})"}) {
    const LessonParseResult bad = parseLesson(
        R"({"steps": [)" + twoSteps + R"({"title": "C", "scene": "builtin:default", "notes": )" + notes + "}]}",
        "lesson.json", {});
    ASSERT_EQ(bad.errors.size(), 1u) << bad.describe();
    const std::string said = bad.errors[0].keyPath + ": " + bad.errors[0].message;
    EXPECT_TRUE(quoted(said)) << "docs/lesson-format.md does not quote: " << said;
  }
}

// The table of built-in challenges names exactly the ones there are.
TEST(LessonFormatDoc, BuiltinChallengesTableListsEveryBuiltinChallenge) {
  const std::string doc = readDoc("lesson-format.md");
  const std::size_t from = doc.find("Built-in challenges");
  ASSERT_NE(from, std::string::npos);
  std::istringstream table(doc.substr(from, doc.find("\n## ", from) - from));
  const std::regex row(R"(^\| `(challenge-[a-z-]+)` \|)");
  std::vector<std::string> documented;
  for (std::string line; std::getline(table, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) {
      documented.push_back(m[1].str());
    }
  }
  std::vector<std::string> builtin;
  for (const BuiltinChallenge& b : builtinChallenges()) {
    builtin.emplace_back(b.id);
  }
  EXPECT_EQ(documented, builtin);
}

}  // namespace
}  // namespace lightlab::lesson_format_doc_tests

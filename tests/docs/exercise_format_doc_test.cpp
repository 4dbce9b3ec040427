// docs/exercise-format.md against the code: its example is a valid exercise,
// its table of functions is exactly the seam table with its signatures, and
// each refused loop it shows gets the message it shows.

#include "lightlab/exercise.hpp"
#include "lightlab/exercise_code.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace lightlab {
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

TEST(ExerciseFormatDoc, ExampleIsAValidExercise) {
  const std::string doc = readDoc("exercise-format.md");
  ASSERT_FALSE(doc.empty()) << "cannot read docs/exercise-format.md";
  const auto folder = std::filesystem::temp_directory_path() / "lightlab-exercise-doc";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "my-scene.json") << R"({"objects": [{"mesh": "sphere"}]})";
  const ExerciseParseResult r = parseExercise(firstJsonBlock(doc), "docs/exercise-format.md", folder);
  std::filesystem::remove_all(folder);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.exercise->cases.size(), 3u);
  EXPECT_EQ(r.exercise->cases[2].scene.lighting.shading, ShadingMode::Vertex);
  EXPECT_EQ(r.exercise->cases[1].points, 2.0);
  EXPECT_EQ(r.exercise->maxLoopIterations, kDefaultMaxLoopIterations);
}

// "Texts in several languages": its task and case read as an exercise's,
// each language with its text.
TEST(ExerciseFormatDoc, TextsInSeveralLanguagesExampleIsValid) {
  const std::string doc = readDoc("exercise-format.md");
  const std::size_t from = doc.find("## Texts in several languages");
  ASSERT_NE(from, std::string::npos);
  const std::string fields = firstJsonBlock(doc.substr(from));
  const ExerciseParseResult r = parseExercise(
      R"({"version": 1, "id": "exercise-doc", "title": "T", "replaces": "specularTerm",
          "stub": "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;\n}\n", )" +
          fields + "}",
      "docs/exercise-format.md", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.exercise->taskTranslations.size(), 2u);
  ASSERT_EQ(r.exercise->cases.size(), 1u);
  EXPECT_EQ(r.exercise->cases[0].nameTranslations.at("zh_CN"), "高光");
  EXPECT_EQ(r.exercise->cases[0].hint, "the highlight differs: Phong's term is max(r.v, 0)^alpha");
}

// Under "### Loops": each ```glsl file, then a ```text block with the one
// problem checkStudentCode reports for it, as `describe("student.glsl")`.
TEST(ExerciseFormatDoc, EachRefusedLoopGetsTheMessageShown) {
  const std::string doc = readDoc("exercise-format.md");
  const std::size_t from = doc.find("### Loops");
  ASSERT_NE(from, std::string::npos);
  const std::string section = doc.substr(from, doc.find("\n## ", from) - from);
  const std::regex example("```glsl\n([^`]*)```\n```text\n([^\n]*)\n```");
  std::size_t examples = 0;
  for (auto it = std::sregex_iterator(section.begin(), section.end(), example); it != std::sregex_iterator(); ++it) {
    ++examples;
    const std::string code = (*it)[1].str();
    const auto problems = checkStudentCode(code, *findExerciseSeam("specularTerm"));
    ASSERT_EQ(problems.size(), 1u) << code;
    EXPECT_EQ(problems[0].describe("student.glsl"), (*it)[2].str()) << code;
  }
  EXPECT_GE(examples, 6u) << "while, a bound, the index written, never ending, recursion, the budget";
}

// Rows of "## Functions an exercise can replace": | `name` | `signature` | ... |
TEST(ExerciseFormatDoc, FunctionsTableIsTheSeamTable) {
  const std::string doc = readDoc("exercise-format.md");
  const std::size_t from = doc.find("## Functions an exercise can replace");
  const std::size_t to = doc.find("\n## ", from + 1);
  ASSERT_NE(from, std::string::npos);
  std::istringstream table(doc.substr(from, to - from));
  const std::regex row(R"(^\| `([A-Za-z]+)` \| `([^`]+)` \|)");
  std::set<std::string> documented;
  for (std::string line; std::getline(table, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) {
      continue;
    }
    const ExerciseSeam* seam = findExerciseSeam(m[1].str());
    ASSERT_NE(seam, nullptr) << m[1].str() << " is documented but not a seam";
    EXPECT_EQ(m[2].str(), seam->signature);
    documented.insert(m[1].str());
  }
  EXPECT_EQ(documented.size(), exerciseSeams().size()) << "every seam has its row";
}

}  // namespace
}  // namespace lightlab

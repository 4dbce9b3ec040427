// docs/scene-format.md against the code: its example is the defaults it says
// it is, its list of built-in scenes is complete, and the ranges it states
// are the parameter table's.

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/parameters.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::scene_format_doc_tests {
namespace {

std::string readDoc(const char* name) {
  std::ifstream in(std::string(LIGHTLAB_DOCS_DIR) + "/" + name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

// The text between the first "```json" line and the "```" after it.
std::string firstJsonBlock(const std::string& doc) {
  const std::size_t open = doc.find("```json\n");
  if (open == std::string::npos) {
    return {};
  }
  const std::size_t start = open + 8;
  const std::size_t close = doc.find("\n```", start);
  return close == std::string::npos ? std::string() : doc.substr(start, close - start + 1);
}

std::string number(float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

TEST(SceneFormatDoc, ExampleIsTheDefaultScene) {
  const std::string doc = readDoc("scene-format.md");
  ASSERT_FALSE(doc.empty()) << "cannot read docs/scene-format.md";
  const std::string example = firstJsonBlock(doc);
  ASSERT_FALSE(example.empty()) << "docs/scene-format.md has no ```json example";
  const SceneParseResult r = parseScene(example, "docs/scene-format.md");
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_TRUE(*r.scene == Scene{}) << "the example says it is the defaults but parses to\n" << sceneToJson(*r.scene);
  const SceneParseResult empty = parseScene("{}", "empty");
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(*empty.scene == *r.scene) << "an empty file does not give the example's scene";
}

TEST(SceneFormatDoc, ListsEveryBuiltinScene) {
  const std::string doc = readDoc("scene-format.md");
  const std::size_t section = doc.find("## Built-in scenes");
  ASSERT_NE(section, std::string::npos);
  const std::size_t end = doc.find("\n## ", section + 1);
  std::set<std::string> listed;
  for (const std::string& line : linesOf(doc.substr(section, end - section))) {
    if (line.rfind("| `", 0) == 0) {
      const std::size_t close = line.find('`', 3);
      listed.insert(line.substr(3, close - 3));
    }
  }
  std::set<std::string> shipped;
  for (const BuiltinScene& b : builtinScenes()) {
    shipped.emplace(b.id);
    EXPECT_TRUE(listed.count(std::string(b.id))) << "built-in scene '" << b.id << "' is not listed";
  }
  for (const std::string& id : listed) {
    EXPECT_TRUE(shipped.count(id)) << "the docs list '" << id << "', which is not a built-in scene";
  }
}

// Where the key table documents a row of the parameter table.
std::string_view docKeyOf(std::string_view row) {
  if (row == "background")
    return "| `background`";
  if (row == "fovy_deg")
    return "| `camera.fovy_deg`";
  if (row == "reflectance")
    return "| `objects[i].material.ka`";
  if (row == "shininess")
    return "| `objects[i].material.shininess`";
  return {};
}

// Every row that bounds files to its [min, max] has that range on its line
// of the key table.
TEST(SceneFormatDoc, StatesTheParameterTablesRanges) {
  const std::vector<std::string> lines = linesOf(readDoc("scene-format.md"));
  for (const ParameterRange& row : parameters::kAll) {
    if (row.inFiles != FileLimit::Range) {
      continue;
    }
    const std::string_view key = docKeyOf(row.name);
    ASSERT_FALSE(key.empty()) << "row '" << row.name << "': say here where docs/scene-format.md documents it";
    const std::string range = "[" + number(row.min) + ", " + number(row.max) + "]";
    bool found = false;
    for (const std::string& line : lines) {
      if (line.rfind(key, 0) == 0) {
        found = true;
        EXPECT_NE(line.find(range), std::string::npos) << "expected " << range << " in: " << line;
      }
    }
    EXPECT_TRUE(found) << "no line for " << key;
  }
}

}  // namespace
}  // namespace lightlab::scene_format_doc_tests

// `lightlab render LESSON.json -o FOLDER/`: a handout as a lecturer makes
// one. Each step's image is the still of its scene (the same pixels as
// `lightlab render` of that scene), carries the scene, and is named after
// the step; index.html lists every step; a lesson that cannot be drawn, or
// written, leaves nothing behind.

#include "image/png_file.hpp"

#include "lightlab/builtin_lessons.hpp"
#include "lightlab/lesson.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"

#include "cli/run_lightlab.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

using cli_test::run;
using cli_test::RunResult;
using cli_test::slurp;

std::set<std::string> names(const fs::path& folder) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    out.insert(e.path().filename().string());
  }
  return out;
}

class Handout : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("lightlab-handout-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "sphere.json") << R"({"objects": [{"mesh": "sphere", "material": {"shininess": 10}}],
      "camera": {"eye": [0, 0, 6]}})";
  }
  void TearDown() override { fs::remove_all(dir); }

  fs::path lesson(const std::string& steps) {
    fs::path p = dir / "lesson.json";
    std::ofstream(p) << R"({"title": "Highlights <&> more", "steps": [)" << steps << "]}";
    return p;
  }
  std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }

  fs::path dir;
};

const char* kThreeSteps = R"(
  {"title": "Broad highlight", "scene": "sphere.json", "notes": "α = 10.\n\nA new paragraph & more."},
  {"title": "Smaller: α = 100", "scene": "sphere.json", "set": ["objects[0].material.shininess=100"]},
  {"title": "Phong | Blinn-Phong", "scene": "sphere.json", "tools": {"split": "models"}})";

TEST_F(Handout, OnePngPerStepAndAPageThatListsThem) {
  const RunResult r =
      run("render " + q(lesson(kThreeSteps)) + " -o " + q(dir / "handout/") + " --width 160 --height 96");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path out = dir / "handout";
  EXPECT_EQ(names(out), (std::set<std::string>{"01-broad-highlight.png", "02-smaller-100.png",
                                               "03-phong-blinn-phong.png", "index.html"}));
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("<title>Highlights &lt;&amp;&gt; more</title>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2>2. Smaller: α = 100</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<img src=\"03-phong-blinn-phong.png\" width=\"160\" height=\"96\""), std::string::npos);
  EXPECT_NE(html.find("<p>α = 10.</p>\n<p>A new paragraph &amp; more.</p>"), std::string::npos) << html;
  EXPECT_EQ(html.find("http"), std::string::npos) << "the page needs nothing from elsewhere";

  // Each image is its step's scene, drawn as `lightlab render` draws it.
  for (const auto& [file, alpha] : {std::pair{"01-broad-highlight.png", 10.0f}, {"02-smaller-100.png", 100.0f}}) {
    const PngReadResult png = readPng(out / file);
    ASSERT_TRUE(png.image && png.sceneJson) << file << ": " << png.error;
    const SceneParseResult scene = parseScene(*png.sceneJson, file);
    ASSERT_TRUE(scene.ok()) << scene.describe();
    EXPECT_EQ(scene.scene->objects[0].material.shininess, alpha) << file;
    const fs::path still = dir / (std::string("still-") + file);
    ASSERT_EQ(run("render " + q(dir / "sphere.json") + " --set objects[0].material.shininess=" + std::to_string(alpha) +
                  " -o " + q(still) + " --width 160 --height 96")
                  .exitCode,
              0);
    EXPECT_EQ(readPng(still).image->pixels, png.image->pixels) << file << " is not the still of its step";
  }
  // The split step differs from the plain still of the same scene: both models are drawn.
  EXPECT_NE(readPng(out / "03-phong-blinn-phong.png").image->pixels,
            readPng(out / "01-broad-highlight.png").image->pixels);
}

TEST_F(Handout, TheBuiltinLessonMakesAHandout) {
  const RunResult r = run("render builtin:lesson-lighting -o " + q(dir / "lighting/") + " --width 128 --height 72");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto files = names(dir / "lighting");
  EXPECT_GE(files.size(), 9u);
  EXPECT_TRUE(files.count("index.html"));
  // The normal-matrix steps: M and (M⁻¹)ᵀ shade the same cube differently.
  EXPECT_NE(readPng(dir / "lighting" / "02-normals-transformed-with-m.png").image->pixels,
            readPng(dir / "lighting" / "03-normals-with-the-normal-matrix-m.png").image->pixels);
}

TEST_F(Handout, ABrokenStepWritesNothing) {
  const fs::path l = lesson(R"({"title": "A", "scene": "sphere.json"},
                                {"title": "B", "scene": {"lights": [{"position": [0, 1]}]}})");
  const RunResult r = run("render " + q(l) + " -o " + q(dir / "handout/"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("steps[1].scene.lights[0].position"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "handout"));
}

TEST_F(Handout, ALessonIsAFolderAndRendersAlone) {
  const fs::path l = lesson(kThreeSteps);
  RunResult r = run("render " + q(l) + " -o " + q(dir / "out.png"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("a folder"), std::string::npos) << r.output;
  r = run("render " + q(l) + " " + q(dir / "sphere.json") + " -o " + q(dir / "both/"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  r = run("render " + q(l) + " --sweep objects[0].material.shininess=1,2 -o " + q(dir / "sweep/"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(names(dir), (std::set<std::string>{"lesson.json", "sphere.json"}));
}

TEST_F(Handout, AnUnwritableFolderIsNamedAndLeftAsItWas) {
  const RunResult r = run("render " + q(lesson(kThreeSteps)) + " -o " + q(dir / "no" / "such" / "folder/"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("no/such/folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "no"));
}

// --- In the students' language (issue 24) ------------------------------------

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '"' ? "&quot;" : std::string(1, c);
  }
  return out;
}

// The Spanish of `english` in the shipped catalog (po/es.po, read here as a
// translator's tool reads it), or "" when it has none.
std::string spanish(const std::string& english) {
  static const i18n::Catalog catalog = [] {
    const i18n::PoParse parsed = i18n::parsePo(slurp(fs::path(LIGHTLAB_PO_DIR) / "es.po"));
    return parsed.file ? i18n::Catalog::fromPo(*parsed.file) : i18n::Catalog();
  }();
  const std::string* t = catalog.find("", english);
  return t ? *t : std::string();
}

TEST_F(Handout, TheBuiltinLessonInSpanishHasASpanishPageFromTheCatalog) {
  const RunResult r = run("render builtin:lesson-lighting --lang es -o " + q(dir / "es/") + " --width 64 --height 36");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string html = slurp(dir / "es" / "index.html");
  EXPECT_NE(html.find("<html lang=\"es\">"), std::string::npos) << html.substr(0, 200);
  const std::optional<Lesson> lesson = findBuiltinLesson("lesson-lighting");
  ASSERT_TRUE(lesson);
  const std::string title = spanish(lesson->title);
  ASSERT_FALSE(title.empty()) << "po/es.po has no Spanish for \"" << lesson->title << "\"";
  EXPECT_NE(html.find("<h1>" + escaped(title) + "</h1>"), std::string::npos) << html;
  for (std::size_t i = 0; i < lesson->steps.size(); ++i) {
    const LessonStep& s = lesson->steps[i];
    const std::string number = std::to_string(i + 1) + ". ";
    const std::string stepTitle = spanish(s.title);
    ASSERT_FALSE(stepTitle.empty() || stepTitle == s.title) << "po/es.po: steps[" << i << "].title " << s.title;
    EXPECT_NE(html.find("<h2>" + number + escaped(stepTitle) + "</h2>"), std::string::npos) << stepTitle;
    EXPECT_NE(html.find("alt=\"" + escaped(stepTitle) + "\""), std::string::npos) << stepTitle;
    EXPECT_EQ(html.find("<h2>" + number + escaped(s.title) + "</h2>"), std::string::npos) << "English: " << s.title;
    const std::string notes = spanish(s.notes);
    ASSERT_FALSE(notes.empty() || notes == s.notes) << "po/es.po: steps[" << i << "].notes";
    // Each line of the notes, as the page writes it (a <br> or a paragraph apart).
    std::istringstream lines(notes);
    for (std::string line; std::getline(lines, line);) {
      EXPECT_NE(html.find(escaped(line)), std::string::npos) << line;
    }
    std::istringstream english(s.notes);
    std::string first;
    std::getline(english, first);
    EXPECT_EQ(html.find(escaped(first)), std::string::npos) << "English notes: " << first;
  }
  const std::string footer =
      spanish("Made with LightLab; each image carries its scene: open it in LightLab to explore it.");
  ASSERT_FALSE(footer.empty());
  EXPECT_NE(html.find("<footer>" + escaped(footer) + "</footer>"), std::string::npos) << html;
  // The files keep their English names: links and scripts find them in every language.
  EXPECT_TRUE(fs::exists(dir / "es" / "01-the-point-lighted-cube.png"));
}

TEST_F(Handout, ALessonsOwnTranslationsComeFirstAndZhCnFallsBackToZh) {
  std::ofstream(dir / "own.json") << R"({"title": {"en": "Highlights", "es": "Brillos", "zh": "高光"},
    "steps": [{"title": {"en": "Broad", "es": "Ancho"}, "scene": "sphere.json",
               "notes": {"en": "A broad highlight.", "es": "Un brillo ancho.", "zh": "宽的高光。"}}]})";
  RunResult r = run("render " + q(dir / "own.json") + " --lang es_ES -o " + q(dir / "es/") + " --width 32 --height 18");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string html = slurp(dir / "es" / "index.html");
  EXPECT_NE(html.find("<html lang=\"es\">"), std::string::npos);
  EXPECT_NE(html.find("<h1>Brillos</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2>1. Ancho</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>Un brillo ancho.</p>"), std::string::npos) << html;
  EXPECT_TRUE(fs::exists(dir / "es" / "01-broad.png")) << "named after the English title";

  r = run("render " + q(dir / "own.json") + " --lang zh_CN -o " + q(dir / "zh/") + " --width 32 --height 18");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  html = slurp(dir / "zh" / "index.html");
  EXPECT_NE(html.find("<html lang=\"zh-CN\">"), std::string::npos);
  EXPECT_NE(html.find("<h1>高光</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2>1. Broad</h2>"), std::string::npos) << "no Chinese title: the English";
  EXPECT_NE(html.find("<p>宽的高光。</p>"), std::string::npos) << html;

  r = run("render " + q(dir / "own.json") + " -o " + q(dir / "en/") + " --width 32 --height 18");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  html = slurp(dir / "en" / "index.html");
  EXPECT_NE(html.find("<html lang=\"en\">"), std::string::npos) << "no --lang: English";
  EXPECT_NE(html.find("<h1>Highlights</h1>"), std::string::npos) << html;
}

TEST_F(Handout, AnUnknownLanguageIsRefusedWithTheCodesThereAre) {
  const RunResult r = run("render " + q(lesson(kThreeSteps)) + " --lang fr -o " + q(dir / "fr/"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--lang fr: expected one of en, es, de, zh_CN"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "fr"));
}

}  // namespace
}  // namespace lightlab

// `lightlab render LESSON.json -o FOLDER/`: a handout as a lecturer makes
// one. Each step's image is the still of its scene (the same pixels as
// `lightlab render` of that scene), carries the scene, and is named after
// the step; index.html lists every step; a lesson that cannot be drawn, or
// written, leaves nothing behind.

#include "image/png_file.hpp"

#include "lightlab/lesson.hpp"
#include "lightlab/scene_json.hpp"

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

}  // namespace
}  // namespace lightlab

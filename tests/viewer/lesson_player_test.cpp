#include "viewer/lesson_player.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

class LessonPlayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder = fs::temp_directory_path() / ("lightlab-lesson-player-" + std::to_string(::getpid()));
    fs::create_directories(folder / "scenes");
    fs::create_directories(folder / "elsewhere");
    std::ofstream(folder / "scenes" / "torus.json") << R"({"objects": [{"mesh": "torus"}]})";
    std::ofstream(folder / "scenes" / "lesson.json") << R"({"title": "L", "steps": [
      {"title": "One", "scene": "builtin:default"},
      {"title": "Two", "scene": "torus.json", "set": ["background=0.5"]},
      {"title": "Three", "scene": "builtin:shininess-sweep", "tools": {"open": ["explorer"]}}]})";
  }
  void TearDown() override { fs::remove_all(folder); }

  LessonPlayer opened() {
    const auto read = LessonPlayer::read((folder / "scenes" / "lesson.json").string());
    EXPECT_TRUE(read && read->ok()) << (read ? read->describe() : "not a lesson");
    LessonPlayer p;
    p.open(*read->lesson, folder / "scenes" / "lesson.json");
    return p;
  }

  static std::vector<std::string> titles(const LessonPlayer& p) {
    std::vector<std::string> t;
    for (const LessonStep& s : p.lesson().steps) {
      t.push_back(s.title);
    }
    return t;
  }

  fs::path folder;
};

TEST_F(LessonPlayerTest, ScenesAndOtherFilesAreNoLessons) {
  EXPECT_FALSE(LessonPlayer::read((folder / "scenes" / "torus.json").string()));
  EXPECT_FALSE(LessonPlayer::read("builtin:default"));
  EXPECT_FALSE(LessonPlayer::read("model.gltf"));
  const auto builtin = LessonPlayer::read("builtin:lesson-lighting");
  ASSERT_TRUE(builtin && builtin->ok());
}

TEST_F(LessonPlayerTest, StepsForwardAndBackAndStopsAtTheEnds) {
  LessonPlayer p = opened();
  EXPECT_EQ(p.stepFor(Command::PreviousStep), std::nullopt);
  EXPECT_EQ(p.stepFor(Command::NextStep), 1u);
  EXPECT_EQ(p.stepFor(Command::LastStep), 2u);
  p.setCurrent(2);
  EXPECT_EQ(p.stepFor(Command::NextStep), std::nullopt);
  EXPECT_EQ(p.stepFor(Command::FirstStep), 0u);
  EXPECT_EQ(p.stepFor(Command::Screenshot), std::nullopt);
}

TEST_F(LessonPlayerTest, AddsMovesAndDeletesSteps) {
  LessonPlayer p = opened();
  EXPECT_FALSE(p.edited());
  LessonStep added;
  added.title = "Added";
  added.scene = defaultScene();
  p.insertAfterCurrent(added);
  EXPECT_EQ(titles(p), (std::vector<std::string>{"One", "Added", "Two", "Three"}));
  EXPECT_EQ(p.current(), 1u);
  EXPECT_TRUE(p.edited());
  p.moveCurrent(+1);
  EXPECT_EQ(titles(p), (std::vector<std::string>{"One", "Two", "Added", "Three"}));
  EXPECT_EQ(p.current(), 2u);
  p.moveCurrent(+1);
  p.moveCurrent(+1);  // already last: stays
  EXPECT_EQ(titles(p), (std::vector<std::string>{"One", "Two", "Three", "Added"}));
  EXPECT_EQ(p.current(), 3u);
  p.deleteCurrent();
  EXPECT_EQ(titles(p), (std::vector<std::string>{"One", "Two", "Three"}));
  EXPECT_EQ(p.current(), 2u);
  p.setCurrent(0);
  p.deleteCurrent();
  p.deleteCurrent();
  p.deleteCurrent();  // the last step stays
  EXPECT_EQ(titles(p), std::vector<std::string>{"Three"});
}

TEST_F(LessonPlayerTest, SavedElsewhereItNamesTheSameSceneFiles) {
  LessonPlayer p = opened();
  p.setCurrent(2);
  LessonStep now;
  now.scene = findBuiltinScene("two-lights-torus").value();
  now.tools.split = LessonSplit::Models;
  p.updateCurrent(now);
  p.setCurrentText("Three, changed", "notes");
  const fs::path saved = folder / "elsewhere" / "copy.json";
  ASSERT_EQ(p.saveAs(saved), std::nullopt);
  EXPECT_FALSE(p.edited());
  const LessonParseResult back = loadLessonFile(saved);
  ASSERT_TRUE(back.ok()) << back.describe();
  EXPECT_EQ(back.lesson->steps[1].sceneRef, "../scenes/torus.json");
  EXPECT_EQ(back.lesson->steps[1].scene, p.lesson().steps[1].scene);
  EXPECT_EQ(back.lesson->steps[2].title, "Three, changed");
  EXPECT_EQ(back.lesson->steps[2].scene, findBuiltinScene("two-lights-torus").value());
  EXPECT_EQ(back.lesson->steps[2].tools.split, LessonSplit::Models);
}

TEST_F(LessonPlayerTest, AFailedSaveLeavesNothingAndSaysWhere) {
  LessonPlayer p = opened();
  const fs::path nowhere = folder / "missing-folder" / "lesson.json";
  const auto problem = p.saveAs(nowhere);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("missing-folder"), std::string::npos) << *problem;
  EXPECT_FALSE(fs::exists(nowhere.parent_path()));
}

}  // namespace
}  // namespace lightlab

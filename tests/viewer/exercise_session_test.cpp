// The exercise session without a window: what it hands the grading (the
// exercise and the student's kept work, off the UI thread) and what it does
// with the answer (drawn, or the error kept). The grading is a stand-in
// here; tests/exercises grades for real.
#include "viewer/exercise_session.hpp"
#include "ui/notices.hpp"

#include "lightlab/builtin_exercises.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

struct Call {
  std::string input;
  std::string code;
  double seconds = 0.0;
  std::thread::id thread;
};

class FakeGrading final : public ExerciseGrading {
 public:
  explicit FakeGrading(ExerciseGradeResult answer) : m_answer(std::move(answer)) {}
  ExerciseGradeResult grade(const std::string& input, const std::string& code, double seconds) override {
    std::lock_guard lock(m_mutex);
    m_calls.push_back({input, code, seconds, std::this_thread::get_id()});
    return m_answer;
  }
  std::vector<Call> calls() {
    std::lock_guard lock(m_mutex);
    return m_calls;
  }

 private:
  ExerciseGradeResult m_answer;
  std::mutex m_mutex;
  std::vector<Call> m_calls;
};

class ExerciseSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_folder =
        fs::temp_directory_path() /
        ("lightlab-exercise-session-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_folder);
  }
  void TearDown() override { fs::remove_all(m_folder); }

  // Runs the session's loop turns until its check has ended (or 5 s).
  void settle(ExerciseSession& s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    double now = 0.0;
    do {
      s.update({m_notices, now += 0.1});
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while ((s.liveCheck().phase() != ExerciseLiveCheck::Phase::Idle) && std::chrono::steady_clock::now() < until);
  }

  fs::path m_folder;
  Notices m_notices;
};

ExerciseGradeResult ranAndFailed() {
  ExerciseGradeResult r;
  r.kind = ExerciseGradeResult::Kind::Failed;
  return r;
}

TEST_F(ExerciseSessionTest, TheOpenedWorkIsCheckedOffTheUiThreadAndThenDrawn) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  auto grading = std::make_unique<FakeGrading>(ranAndFailed());
  FakeGrading* fake = grading.get();
  ExerciseSession s;
  s.setGrading(std::move(grading));
  s.setWorkFolder(m_folder);
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  ASSERT_TRUE(s.active());
  EXPECT_EQ(s.ui().text, exercise->stub);
  settle(s);
  const std::vector<Call> calls = fake->calls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].input, "builtin:exercise-phong-specular");
  EXPECT_EQ(calls[0].code, exercise->stub);
  EXPECT_GT(calls[0].seconds, 0.0);
  EXPECT_NE(calls[0].thread, std::this_thread::get_id()) << "the UI thread never waits for a grading process";
  ASSERT_TRUE(s.liveCheck().drawn().has_value());
  EXPECT_EQ(*s.liveCheck().drawn(), exercise->stub);
}

TEST_F(ExerciseSessionTest, CodeThatDoesNotCompileIsNeverDrawn) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  ExerciseGradeResult broken;
  broken.kind = ExerciseGradeResult::Kind::CompileError;
  broken.errors.push_back({3, "'reflekt' : no matching overloaded function found"});
  ExerciseSession s;
  s.setGrading(std::make_unique<FakeGrading>(broken));
  s.setWorkFolder(m_folder);
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  settle(s);
  EXPECT_FALSE(s.liveCheck().drawn().has_value());
  ASSERT_TRUE(s.liveCheck().problem().has_value());
  EXPECT_EQ(s.liveCheck().problem()->errors.at(0).line, 3);
}

TEST_F(ExerciseSessionTest, KeptWorkOpensInsteadOfTheStubAndIsWhatIsChecked) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  fs::create_directories(m_folder);
  const std::string kept = "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 1.0;\n}\n";
  std::ofstream(m_folder / "exercise-phong-specular.glsl") << kept;
  auto grading = std::make_unique<FakeGrading>(ranAndFailed());
  FakeGrading* fake = grading.get();
  ExerciseSession s;
  s.setGrading(std::move(grading));
  s.setWorkFolder(m_folder);
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  EXPECT_EQ(s.ui().text, kept);
  settle(s);
  ASSERT_EQ(fake->calls().size(), 1u);
  EXPECT_EQ(fake->calls()[0].code, kept);
}

TEST_F(ExerciseSessionTest, WithoutGradingNothingIsCheckedOrDrawn) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  ExerciseSession s;  // the browser's: no grading handed in
  s.setWorkFolder(m_folder);
  EXPECT_FALSE(s.available());
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  for (int i = 0; i < 10; ++i) {
    s.update({m_notices, 1.0 + i});
  }
  EXPECT_FALSE(s.liveCheck().drawn().has_value());
  EXPECT_NE(s.liveCheck().phase(), ExerciseLiveCheck::Phase::Checking);
}

TEST(ExerciseInput, ExercisesAreToldFromScenesAndLessons) {
  EXPECT_TRUE(readExerciseInput("builtin:exercise-normal-matrix").has_value());
  EXPECT_TRUE(readExerciseInput("builtin:exercise-normal-matrix")->ok());
  EXPECT_FALSE(readExerciseInput("builtin:default").has_value()) << "a built-in scene";
  EXPECT_FALSE(readExerciseInput("builtin:lesson-lighting").has_value()) << "a built-in lesson";
  const fs::path dir = fs::temp_directory_path() / "lightlab-exercise-input";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << R"({"version": 1, "objects": []})";
  std::ofstream(dir / "broken-exercise.json") << R"({"version": 1, "replaces": "specularTerm", "cases": []})";
  EXPECT_FALSE(readExerciseInput((dir / "scene.json").string()).has_value());
  const auto broken = readExerciseInput((dir / "broken-exercise.json").string());
  ASSERT_TRUE(broken.has_value()) << "an exercise file, read as one";
  EXPECT_FALSE(broken->ok()) << "and its errors reported";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightlab

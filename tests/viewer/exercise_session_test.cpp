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
#include <utility>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

struct Call {
  std::string input;
  std::string code;
  double seconds = 0.0;
  std::thread::id thread;
};

// Answers each job on a worker thread, as the desktop's does; the session
// polls it from its loop turns.
class FakeGrading final : public ExerciseGrading {
 public:
  explicit FakeGrading(ExerciseGradeResult answer) : m_answer(std::move(answer)) {}

  class Job final : public ExerciseGradeJob {
   public:
    Job(FakeGrading& grading, Call call) {
      m_thread = std::thread([this, &grading, call = std::move(call)]() mutable {
        call.thread = std::this_thread::get_id();
        ExerciseGradeResult r = grading.record(std::move(call));
        std::lock_guard lock(m_mutex);
        m_result = std::move(r);
      });
    }
    ~Job() override { m_thread.join(); }
    std::optional<ExerciseGradeResult> poll() override {
      std::lock_guard lock(m_mutex);
      return std::exchange(m_result, std::nullopt);
    }
    double secondsToNextPoll() const override { return 0.01; }
    bool drawsInViewerContext() const override { return false; }

   private:
    std::mutex m_mutex;
    std::optional<ExerciseGradeResult> m_result;
    std::thread m_thread;
  };

  std::unique_ptr<ExerciseGradeJob> start(const Exercise&, const std::string& input, const std::string& code,
                                          double seconds) override {
    return std::make_unique<Job>(*this, Call{input, code, seconds, {}});
  }
  ExerciseGradeResult record(Call call) {
    std::lock_guard lock(m_mutex);
    m_calls.push_back(std::move(call));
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

  // `s` opened on exercise-phong-specular with its work in `folder` and a
  // grading that answers `answer`; the grading, to see what it was asked.
  FakeGrading* openPhong(ExerciseSession& s, ExerciseGradeResult answer, const fs::path& folder) {
    auto grading = std::make_unique<FakeGrading>(std::move(answer));
    FakeGrading* fake = grading.get();
    s.setGrading(std::move(grading));
    s.setWorkFolder(folder);
    s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *findBuiltinExercise("exercise-phong-specular"));
    return fake;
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
  ExerciseSession s;
  FakeGrading* fake = openPhong(s, ranAndFailed(), m_folder);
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

// Grade after the live check: the same grader on the same cases has the
// verdict already; grading again would double the student's wait.
TEST_F(ExerciseSessionTest, GradeTakesTheSettledCheckOfTheSameTextAndGradesOnlyWhatItHasNot) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  ExerciseSession s;
  FakeGrading* fake = openPhong(s, ranAndFailed(), m_folder);
  settle(s);
  ASSERT_EQ(fake->calls().size(), 1u);
  s.grade({m_notices, 10.0});
  s.update({m_notices, 10.1});
  EXPECT_EQ(fake->calls().size(), 1u) << "the check of this text was its grade";
  EXPECT_TRUE(s.ui().graded);
  EXPECT_FALSE(s.ui().grading);

  // A check still running for this text becomes the verdict when it ends.
  ExerciseSession waiting;
  FakeGrading* secondFake = openPhong(waiting, ranAndFailed(), m_folder / "waiting");
  waiting.update({m_notices, 0.0});  // the check starts
  ASSERT_EQ(waiting.liveCheck().phase(), ExerciseLiveCheck::Phase::Checking);
  waiting.grade({m_notices, 0.05});
  EXPECT_TRUE(waiting.ui().grading);
  settle(waiting);
  waiting.update({m_notices, 20.0});
  EXPECT_EQ(secondFake->calls().size(), 1u);
  EXPECT_TRUE(waiting.ui().graded);
}

TEST_F(ExerciseSessionTest, GradeRunsItsOwnWhenTheCheckTimedOut) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  ExerciseGradeResult late;
  late.kind = ExerciseGradeResult::Kind::TimedOut;
  ExerciseSession s;
  FakeGrading* fake = openPhong(s, late, m_folder);
  settle(s);
  ASSERT_EQ(fake->calls().size(), 1u);
  s.grade({m_notices, 10.0});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  double now = 10.0;
  while (s.ui().grading && std::chrono::steady_clock::now() < until) {
    s.update({m_notices, now += 0.1});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(fake->calls().size(), 2u) << "a time limit may go otherwise on a second try";
  EXPECT_TRUE(s.ui().graded);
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
  ExerciseSession s;
  FakeGrading* fake = openPhong(s, ranAndFailed(), m_folder);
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

// A job as the page's are: it works in slices, in the viewer's context.
class SlicedGrading final : public ExerciseGrading {
 public:
  class Job final : public ExerciseGradeJob {
   public:
    explicit Job(int slices) : m_left(slices) {}
    std::optional<ExerciseGradeResult> poll() override {
      if (--m_left > 0) {
        return std::nullopt;
      }
      return ranAndFailed();
    }
    double secondsToNextPoll() const override { return 0.0; }
    bool drawsInViewerContext() const override { return true; }

   private:
    int m_left;
  };
  std::unique_ptr<ExerciseGradeJob> start(const Exercise&, const std::string&, const std::string&, double) override {
    return std::make_unique<Job>(3);
  }
  void beginTurn() override { ++turns; }
  int turns = 0;
};

TEST_F(ExerciseSessionTest, ASlicedJobKeepsTheLoopTurningAndGivesTheWindowItsFramebufferBack) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  auto grading = std::make_unique<SlicedGrading>();
  SlicedGrading* sliced = grading.get();
  ExerciseSession s;
  s.setGrading(std::move(grading));
  s.setWorkFolder(m_folder);
  int restored = 0;
  s.setHooks({[&restored] { ++restored; }, {}});
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  s.update({m_notices, 0.0});  // starts the check
  EXPECT_EQ(s.liveCheck().phase(), ExerciseLiveCheck::Phase::Checking);
  EXPECT_EQ(s.secondsToNextUpdate(0.0), 0.0) << "the next slice is due at once";
  s.update({m_notices, 0.01});
  s.update({m_notices, 0.02});
  s.update({m_notices, 0.03});
  EXPECT_EQ(s.liveCheck().phase(), ExerciseLiveCheck::Phase::Idle);
  EXPECT_TRUE(s.liveCheck().drawn().has_value());
  EXPECT_EQ(restored, 3) << "after every turn that drew offscreen";
  EXPECT_EQ(sliced->turns, 4);
  EXPECT_LT(s.secondsToNextUpdate(0.04), 0.0) << "nothing left to do";
}

TEST_F(ExerciseSessionTest, AGlslFileLoadsIntoTheOpenExerciseAndIsCheckedNext) {
  const auto exercise = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(exercise);
  fs::create_directories(m_folder);
  const fs::path file = m_folder / "specularTerm.glsl";
  const std::string theirs = "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.5;\n}\n";
  std::ofstream(file) << theirs;
  ExerciseSession none;
  EXPECT_FALSE(none.loadFunction({m_notices, 0.0}, file)) << "no exercise open";

  auto grading = std::make_unique<FakeGrading>(ranAndFailed());
  FakeGrading* fake = grading.get();
  ExerciseSession s;
  s.setGrading(std::move(grading));
  s.setWorkFolder(m_folder / "work");
  int written = 0;
  s.setHooks({{}, [&written] { ++written; }});
  s.open({m_notices, 0.0}, "builtin:exercise-phong-specular", *exercise);
  settle(s);
  ASSERT_TRUE(s.loadFunction({m_notices, 1.0}, file));
  EXPECT_EQ(s.ui().text, theirs);
  EXPECT_GE(written, 1) << "the loaded function is kept (the browser copies it into its storage)";
  settle(s);
  ASSERT_EQ(fake->calls().size(), 2u);
  EXPECT_EQ(fake->calls()[1].code, theirs);
  EXPECT_EQ(s.functionFileName(), "specularTerm.glsl") << "the file a student hands in";
  ASSERT_FALSE(s.saveFunction(m_folder / "out.glsl").has_value());
  std::ifstream in(m_folder / "out.glsl");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), theirs);
}

TEST_F(ExerciseSessionTest, InTheBrowserAFilesWorkIsKeptByItsNameNotItsUploadFolder) {
  const auto builtin = findBuiltinExercise("exercise-phong-specular");
  ASSERT_TRUE(builtin);
  const auto workFileFor = [&](bool byName, const char* upload) {
    ExerciseSession s;
    s.setWorkFolder(m_folder / "work");
    s.setFilesKeptByName(byName);
    s.open({m_notices, 0.0}, (m_folder / "uploads" / upload / "mine.json").string(), *builtin);
    return s.workFile();
  };
  EXPECT_EQ(workFileFor(true, "1"), workFileFor(true, "2")) << "each pick copies the file into a new folder";
  EXPECT_NE(workFileFor(false, "1"), workFileFor(false, "2")) << "the desktop: two files may share an id";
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

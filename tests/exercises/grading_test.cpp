// Grading against the reference, through gradeExercise's child process and
// headless GL: every built-in's reference solution passes; each classic
// mistake fails on the case whose hint names it (and that case is the first
// to fail, so the verdict names it); a syntax error, an endless loop and an
// #include are each reported as what they are; code the loop rule accepts
// that still runs too long ends at the time limit.

#include "headless/exercise_grader.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/exercise_code.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::grading_tests {
namespace {

std::string readData(const std::string& name) {
  std::ifstream in(std::string(LIGHTLAB_EXERCISE_DATA) + "/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  EXPECT_FALSE(s.str().empty()) << name;
  return s.str();
}

GradeReport grade(const std::string& id, const std::string& file, double timeLimit = 60.0) {
  const auto exercise = findBuiltinExercise(id);
  EXPECT_TRUE(exercise) << id;
  GradeOptions options;
  options.timeLimitSeconds = timeLimit;
  return gradeExercise(*exercise, readData(file), options);
}

class ReferenceSolution : public testing::TestWithParam<std::string> {};

TEST_P(ReferenceSolution, PassesEveryCase) {
  const GradeReport r = grade(GetParam(), GetParam() + "/solution.glsl");
  EXPECT_EQ(r.outcome, GradeOutcome::Passed) << r.message << "\n" << r.compileLog;
  EXPECT_EQ(r.cases.size(), findBuiltinExercise(GetParam())->cases.size());
  for (const CaseResult& c : r.cases) {
    EXPECT_TRUE(c.passed) << c.name << ": worst " << c.worst;
    EXPECT_GT(c.pixels, 2000u) << c.name << ": the case shows too little to compare";
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinExercises, ReferenceSolution,
                         testing::Values("exercise-point-light", "exercise-normal-matrix", "exercise-phong-specular",
                                         "exercise-attenuation", "exercise-blinn-phong"),
                         [](const auto& param) {
                           std::string name = param.param.substr(9);
                           std::erase(name, '-');
                           return name;
                         });

struct Mistake {
  const char* exercise;
  const char* file;
  std::size_t failingCase;  ///< the case whose hint names the mistake, 0-based
  const char* hintWords;    ///< words of that hint
};

class ClassicMistake : public testing::TestWithParam<Mistake> {};

TEST_P(ClassicMistake, FailsFirstOnTheCaseWhoseHintNamesIt) {
  const Mistake& m = GetParam();
  const GradeReport r = grade(m.exercise, std::string(m.exercise) + "/" + m.file);
  ASSERT_EQ(r.outcome, GradeOutcome::Failed) << r.message << "\n" << r.compileLog;
  ASSERT_LT(m.failingCase, r.cases.size());
  EXPECT_FALSE(r.cases[m.failingCase].passed);
  EXPECT_EQ(r.firstFailing(), m.failingCase) << r.message;
  EXPECT_NE(r.cases[m.failingCase].hint.find(m.hintWords), std::string::npos) << r.cases[m.failingCase].hint;
  EXPECT_NE(r.message.find("(case " + std::to_string(m.failingCase + 1) + ", "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(m.hintWords), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(
    BuiltinExercises, ClassicMistake,
    testing::Values(
        Mistake{"exercise-point-light", "mistake-light-from-origin.glsl", 0, "not normalize(lightPosition)"},
        Mistake{"exercise-point-light", "mistake-no-max.glsl", 1, "max(n.l, 0), never negative"},
        Mistake{"exercise-normal-matrix", "mistake-not-normalised.glsl", 1, "normalise it"},
        Mistake{"exercise-normal-matrix", "mistake-model-matrix.glsl", 2, "inverse transpose"},
        Mistake{"exercise-phong-specular", "mistake-blinn-phong.glsl", 0, "r.v"},
        Mistake{"exercise-phong-specular", "mistake-unlit-side.glsl", 1, "0 on the unlit side"},
        Mistake{"exercise-phong-specular", "mistake-exponent-before-max.glsl", 2, "clamp before the exponent"},
        Mistake{"exercise-attenuation", "mistake-linear-only.glsl", 0, "1 / (a + b d + c d^2)"},
        Mistake{"exercise-attenuation", "mistake-ambient-attenuated.glsl", 1, "ambient term is attenuated"},
        Mistake{"exercise-attenuation", "mistake-specular-not-attenuated.glsl", 2, "specular term is attenuated"},
        Mistake{"exercise-blinn-phong", "mistake-phong-r-dot-v.glsl", 0, "n.h"},
        Mistake{"exercise-blinn-phong", "mistake-unlit-side.glsl", 1, "0 on the unlit side"}),
    [](const auto& param) {
      std::string name = std::string(param.param.exercise).substr(9) + "_" + param.param.file;
      std::erase_if(name, [](char c) { return c == '-' || c == '.'; });
      return name;
    });

TEST(Grading, ASyntaxErrorIsACompileErrorAtTheStudentsLine) {
  const GradeReport r = grade("exercise-phong-specular", "syntax-error.glsl");
  ASSERT_EQ(r.outcome, GradeOutcome::CompileError) << r.message;
  ASSERT_FALSE(r.problems.empty()) << r.compileLog;
  // The statement without its ';' is on line 4; Mesa reports the token after it, line 5.
  EXPECT_GE(r.problems[0].line, 4) << r.compileLog;
  EXPECT_LE(r.problems[0].line, 5) << r.compileLog;
  EXPECT_NE(r.message.find("student.glsl:"), std::string::npos) << r.message;
  EXPECT_TRUE(r.cases.empty());
}

TEST(Grading, AnEndlessLoopIsRefusedAtItsLineBeforeAnythingIsCompiled) {
  const GradeReport r = grade("exercise-phong-specular", "endless-loop.glsl", 3.0);
  ASSERT_EQ(r.outcome, GradeOutcome::Refused) << r.message;
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].line, 4);
  EXPECT_NE(r.problems[0].message.find("`while` loops are not allowed"), std::string::npos) << r.problems[0].message;
  EXPECT_NE(r.message.find("student.glsl:4: "), std::string::npos) << r.message;
  EXPECT_FALSE(r.timedOut);
  EXPECT_TRUE(r.compileLog.empty());
  EXPECT_TRUE(r.cases.empty());
}

TEST(Grading, WhileTrueAndSixtyThousandSquaredAreRefusedAtTheirLines) {
  const GradeReport endless = grade("exercise-phong-specular", "while-true.glsl");
  ASSERT_EQ(endless.outcome, GradeOutcome::Refused) << endless.message;
  ASSERT_EQ(endless.problems.size(), 1u);
  EXPECT_EQ(endless.problems[0].line, 4);
  const GradeReport hours = grade("exercise-phong-specular", "nested-60000.glsl");
  ASSERT_EQ(hours.outcome, GradeOutcome::Refused) << hours.message;
  ASSERT_EQ(hours.problems.size(), 1u);
  EXPECT_EQ(hours.problems[0].line, 5);
  EXPECT_EQ(hours.problems[0].message,
            "these loops run 3 600 000 000 times per call; the exercise allows at most 4096");
}

// The time limit stays as the second guard: code within an exercise's
// budget of a million iterations per call passes the rule and still runs
// far longer than the limit on a software renderer.
TEST(Grading, LoopsWithinABudgetThatRunTooLongEndAtTheTimeLimit) {
  const ExerciseParseResult parsed = loadExerciseFile(std::string(LIGHTLAB_EXERCISE_DATA) + "/million-iterations.json");
  ASSERT_TRUE(parsed.ok()) << parsed.describe();
  const std::string code = readData("heavy-loops.glsl");
  EXPECT_TRUE(checkStudentCode(code, *parsed.exercise).empty());
  EXPECT_FALSE(checkStudentCode(code, parsed.exercise->seam()).empty()) << "over the default budget";
  GradeOptions options;
  options.timeLimitSeconds = 2.0;
  const auto start = std::chrono::steady_clock::now();
  const GradeReport r = gradeExercise(*parsed.exercise, code, options);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.outcome, GradeOutcome::TimedOut) << r.message;
  EXPECT_TRUE(r.timedOut);
  EXPECT_EQ(
      r.message,
      "did not finish within 2 s: does it do too much work per pixel (loops inside loops, long loops around pow)?");
  EXPECT_LT(took, 10.0);  // killed at the limit, not left to run
}

TEST(Grading, AnIncludeIsRefusedBeforeAnythingIsCompiled) {
  const GradeReport r = grade("exercise-phong-specular", "include-passwd.glsl");
  ASSERT_EQ(r.outcome, GradeOutcome::Refused) << r.message;
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].line, 1);
  EXPECT_NE(r.message.find("`#include` is not allowed"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("root:"), std::string::npos);  // nothing of the file was read
  EXPECT_TRUE(r.compileLog.empty());
}

TEST(Grading, TheReportSurvivesItsJson) {
  GradeReport r;
  r.outcome = GradeOutcome::Failed;
  r.message = "case 2, \"x\" fails: h";
  r.cases = {{"a", true, 100, 1.0, 2, "", 1.0, {}}, {"x", false, 50, 0.5, 90, "h", 1.0, {}}};
  r.problems = {{3, "error: x"}};
  r.compileLog = "log";
  const auto back = gradeReportFromJson(gradeReportToJson(r, *findBuiltinExercise("exercise-blinn-phong")));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->outcome, r.outcome);
  EXPECT_EQ(back->message, r.message);
  EXPECT_EQ(back->cases, r.cases);
  EXPECT_EQ(back->problems, r.problems);
  EXPECT_EQ(back->compileLog, r.compileLog);
  EXPECT_FALSE(gradeReportFromJson("{\"outcome\": \"maybe\"}"));
}

}  // namespace
}  // namespace lightlab::grading_tests

// The desktop's grading for the viewer: headless/exercise_grader's child
// process. The one viewer file that uses headless/ (desktop only; the
// browser build does not compile it).
#include "viewer/exercise_grading.hpp"

#include "headless/exercise_grader.hpp"

#include <chrono>
#include <cstdio>

namespace lightlab {

namespace {

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", share * 100.0);
  return text;
}

ExerciseGradeResult readReport(const GradeReport& report) {
  ExerciseGradeResult r;
  switch (report.outcome) {
    case GradeOutcome::Passed: r.kind = ExerciseGradeResult::Kind::Passed; break;
    case GradeOutcome::Failed: r.kind = ExerciseGradeResult::Kind::Failed; break;
    case GradeOutcome::Refused:
    case GradeOutcome::CompileError: r.kind = ExerciseGradeResult::Kind::CompileError; break;
    case GradeOutcome::TimedOut: r.kind = ExerciseGradeResult::Kind::TimedOut; break;
    case GradeOutcome::Error: r.kind = ExerciseGradeResult::Kind::Error; break;
  }
  for (const StudentCodeProblem& p : report.problems) {
    r.errors.push_back(ExerciseLineError{p.line, p.message});
  }
  if (r.kind == ExerciseGradeResult::Kind::CompileError && r.errors.empty() && !report.compileLog.empty()) {
    r.errors.push_back(ExerciseLineError{0, report.compileLog});  // errors outside the student's lines only
  }
  for (const CaseResult& c : report.cases) {
    ExerciseCaseLine line;
    line.name = c.name;
    line.passed = c.passed;
    line.detail =
        c.passed ? percent(c.shareWithin) + " of " + std::to_string(c.pixels) + " pixels within 3/255 of the reference"
                 : c.hint + " (" + percent(c.shareWithin) + " within 3/255, worst " + std::to_string(c.worst) + "/255)";
    r.cases.push_back(std::move(line));
  }
  r.firstFailing = report.firstFailing();
  r.message = report.message;
  return r;
}

class DesktopGrading final : public ExerciseGrading {
 public:
  ExerciseGradeResult grade(const Exercise& exercise, const std::string& code, double seconds) override {
    GradeOptions options;
    options.timeLimitSeconds = seconds;
    options.studentFileName = "student.glsl";
    const auto start = std::chrono::steady_clock::now();
    ExerciseGradeResult r = readReport(gradeExercise(exercise, code, options));
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
};

}  // namespace

std::unique_ptr<ExerciseGrading> makeExerciseGrading() {
  return std::make_unique<DesktopGrading>();
}

}  // namespace lightlab

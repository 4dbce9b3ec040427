#pragma once

#include "ui/exercise_panel.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace lightlab {

/// What one run of the grader found about a student's function, in the
/// panel's terms (headless/exercise_grader.hpp's GradeReport, read for the
/// viewer).
struct ExerciseGradeResult {
  enum class Kind {
    Passed,        ///< every case matches the reference
    Failed,        ///< compiled and ran in time; a case differs (firstFailing)
    CompileError,  ///< refused or did not compile: `errors`
    TimedOut,      ///< did not finish within the time limit
    Error,         ///< grading itself failed: `message`
  };
  Kind kind = Kind::Error;
  std::vector<ExerciseLineError> errors;  ///< at the student's lines
  std::vector<ExerciseCaseLine> cases;    ///< every case, when it compiled
  std::size_t firstFailing = 0;           ///< index into cases; cases.size() when none failed
  std::string message;                    ///< the grader's verdict in one line
  double seconds = 0.0;                   ///< how long the run took, for the status line

  /// Compiled and finished within the time limit: safe to draw in the
  /// viewer's own GL context.
  bool ran() const { return kind == Kind::Passed || kind == Kind::Failed; }
};

/// The grader as the viewer uses it: a student's function run in the
/// grader's child process, with a time limit. An interface because the
/// browser has no child processes: the desktop's entry point
/// (run_viewer.cpp) hands the viewer makeExerciseGrading(); the browser's
/// hands it nothing, and the Exercises menu says they need the desktop app.
class ExerciseGrading {
 public:
  virtual ~ExerciseGrading() = default;

  /// Grades `code` against the exercise `exerciseInput` names
  /// (builtin:exercise-ID or an exercise file's absolute path) with the
  /// time limit `seconds`. Blocks until the grading has ended or was
  /// stopped: the viewer calls it off the UI thread. Safe to call from
  /// several threads at once.
  virtual ExerciseGradeResult grade(const std::string& exerciseInput, const std::string& code, double seconds) = 0;
};

/// The desktop's: `lightlab grade EXERCISE /dev/stdin --json --time-limit S`
/// started afresh from this binary (posix_spawn), the code written to its
/// standard input, its JSON report read back. That is
/// headless/exercise_grader's gradeExercise, whose forked child has its own
/// EGL context and the time limit; run from a new process rather than
/// forked from the viewer, whose GL driver and threads a fork would copy
/// mid-flight (a lock held by another thread stays locked in the child).
std::unique_ptr<ExerciseGrading> makeExerciseGrading();

}  // namespace lightlab

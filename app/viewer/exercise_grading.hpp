#pragma once

#include "ui/exercise_panel.hpp"

#include "lightlab/exercise.hpp"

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

  /// Grades `code` with the time limit `seconds`. Blocks until the child
  /// has ended or was killed: the viewer calls it off the UI thread. Safe
  /// to call from several threads at once.
  virtual ExerciseGradeResult grade(const Exercise& exercise, const std::string& code, double seconds) = 0;
};

/// The desktop's (headless/exercise_grader's gradeExercise: a forked child
/// with its own EGL context).
std::unique_ptr<ExerciseGrading> makeExerciseGrading();

}  // namespace lightlab

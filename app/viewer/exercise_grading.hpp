#pragma once

#include "ui/exercise_panel.hpp"

#include "lightlab/exercise.hpp"
#include "lightlab/grade_report.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// Words for a person (the current language) or for a line printed for
/// tests to read (English, whatever the language).
enum class Wording { Translated, English };
/// `english` (marked for the extractor with i18n::trNoop) in that wording.
/// Translated only on the thread that draws (the catalogs are read there).
const char* worded(Wording wording, const char* english);

/// A case's measurement as the grader gave it, worded when it is shown.
struct ExerciseCaseMeasure {
  bool passed = false;
  std::size_t pixels = 0;
  double shareWithin = 0.0;
  int worst = 0;
  std::string hint;  ///< the exercise's, set only when it failed
};

/// "99.2 % of 4096 pixels within 3/255 of the reference", or the hint and
/// how far off it is.
std::string caseDetail(const ExerciseCaseMeasure& m, Wording wording);

/// What one run of the grader found about a student's function, in the
/// panel's terms (core's GradeReport, read for the viewer).
struct ExerciseGradeResult {
  enum class Kind {
    Passed,        ///< every case matches the reference
    Failed,        ///< compiled and ran; a case differs (firstFailing)
    Refused,       ///< checkStudentCode refused it before compiling: `errors`
    CompileError,  ///< did not compile: `errors`
    TimedOut,      ///< did not finish within the time limit (the desktop's process)
    Error,         ///< grading itself failed: `message`
  };
  Kind kind = Kind::Error;
  std::vector<ExerciseLineError> errors;      ///< at the student's lines
  std::vector<ExerciseCaseLine> cases;        ///< every case, when it compiled (its detail in English)
  std::vector<ExerciseCaseMeasure> measures;  ///< the same cases' numbers, to word them in the current language
  std::size_t firstFailing = 0;               ///< index into cases; cases.size() when none failed
  std::string message;                        ///< the grader's verdict in one line
  double seconds = 0.0;                       ///< how long the run took, for the status line

  /// Compiled and every case drawn: safe to draw in the viewer's own GL context.
  bool ran() const { return kind == Kind::Passed || kind == Kind::Failed; }
  /// Refused or did not compile: `errors` are at the student's lines.
  bool hasLineErrors() const { return kind == Kind::Refused || kind == Kind::CompileError; }
};

/// A grade report read for the viewer (both gradings give one).
ExerciseGradeResult exerciseGradeResult(const GradeReport& report);

/// One check or grade under way. Made by ExerciseGrading::start and polled
/// once a loop turn on the UI thread until it hands its result over.
class ExerciseGradeJob {
 public:
  /// The desktop's waits for its worker thread (its process ends within
  /// its time limit); the page's frees its GL objects (the context must be current).
  virtual ~ExerciseGradeJob() = default;

  /// Does this turn's share of the work and returns the result once there
  /// is one (then never again). The page's job grades cases here, in the
  /// current GL context, and leaves an offscreen framebuffer bound:
  /// drawsInViewerContext() says so, and the caller binds the window's again.
  virtual std::optional<ExerciseGradeResult> poll() = 0;
  /// Seconds until poll() has something to do: 0 while it grades in slices
  /// (the loop must come round again at once), a polling interval while a
  /// worker runs.
  virtual double secondsToNextPoll() const = 0;
  virtual bool drawsInViewerContext() const = 0;
};

/// Grading as the viewer uses it, for the live check and for Grade. An
/// interface because the two platforms run a student's code differently:
///  - the desktop (makeExerciseGrading(), handed in by run_viewer.cpp):
///    `lightlab grade --json` in a process of its own with a time limit,
///    waited for on a worker thread;
///  - the web page (makeInPageExerciseGrading(), handed in by web_main.cpp):
///    render/exercise_case_grader in the page's own WebGL context, a few
///    cases a loop turn (within kInPageSliceSeconds), so the page keeps
///    drawing. Safe without a process because checkStudentCode refuses any
///    code whose work is not bounded before it is compiled.
/// Both read the same engine's GradeReport, so their verdicts agree.
class ExerciseGrading {
 public:
  virtual ~ExerciseGrading() = default;

  /// Starts grading `code` against `exercise`, which `exerciseInput` names
  /// (builtin:exercise-ID or an exercise file's absolute path: the
  /// desktop's process reads it again), with the time limit `seconds`
  /// (the desktop's process; the page's rule bounds the work instead).
  virtual std::unique_ptr<ExerciseGradeJob> start(const Exercise& exercise, const std::string& exerciseInput,
                                                  const std::string& code, double seconds) = 0;
  /// A new loop turn begins: the page's jobs share one slice of it.
  virtual void beginTurn() {}
};

/// How long the page's jobs grade in one loop turn, together: a case is
/// three 256×256 renders, a few milliseconds each on SwiftShader.
inline constexpr double kInPageSliceSeconds = 0.03;

/// The desktop's: `lightlab grade EXERCISE /dev/stdin --json --time-limit S`
/// started afresh from this binary (posix_spawn), the code written to its
/// standard input, its JSON report read back. That is
/// headless/exercise_grader's gradeExercise, whose forked child has its own
/// EGL context and the time limit; run from a new process rather than
/// forked from the viewer, whose GL driver and threads a fork would copy
/// mid-flight (a lock held by another thread stays locked in the child).
/// viewer/exercise_grading.cpp, desktop only.
std::unique_ptr<ExerciseGrading> makeExerciseGrading();

/// The web page's (viewer/exercise_grading_in_page.cpp, both builds).
std::unique_ptr<ExerciseGrading> makeInPageExerciseGrading();

}  // namespace lightlab

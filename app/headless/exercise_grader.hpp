#pragma once

// Grading a student's function: every test case of the exercise rendered
// with the student's function in place of the shipped one and with the
// shipped program (the reference), compared pixel by pixel. The GL work runs
// in a child process with a time limit, so a student's endless loop (or a
// crash in the driver) costs the caller nothing: `lightlab grade` uses it,
// and the viewer checks a student's code with it before that code ever runs
// in its own GL context.

#include "lightlab/exercise.hpp"
#include "lightlab/exercise_code.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

inline constexpr double kDefaultGradeTimeLimit = 10.0;  ///< seconds
inline constexpr int kGradeImageSize = 256;             ///< each case is rendered at this size, square
/// Pixels this close to a silhouette (an object's edge against the
/// background or another object) are not compared: coverage there differs
/// by rasterisation, not by the equation.
inline constexpr int kGradeSilhouetteMargin = 2;

struct GradeOptions {
  double timeLimitSeconds = kDefaultGradeTimeLimit;  ///< for the whole child (compile and every case)
  std::string studentFileName = "student.glsl";      ///< how messages name the student's code
  int size = kGradeImageSize;
};

/// One test case's outcome.
struct CaseResult {
  std::string name;
  bool passed = false;
  std::size_t pixels = 0;    ///< interior pixels compared
  double shareWithin = 0.0;  ///< of those, the share within 3/255 of the reference
  int worst = 0;             ///< the largest difference of any compared pixel, 0..255
  std::string hint;          ///< the case's hint; set only when it failed
  friend bool operator==(const CaseResult&, const CaseResult&) = default;
};

enum class GradeOutcome {
  Passed,        ///< every case within the tolerance
  Failed,        ///< a case differs from the reference (firstFailing names it)
  Refused,       ///< the code holds what a student's file may not (problems), nothing was compiled
  CompileError,  ///< it does not compile (problems: the compiler's errors at the student's lines)
  TimedOut,      ///< the child did not finish within the time limit
  Error,         ///< grading itself failed (no GL, the shaders' seam missing, the child crashed): message
};

struct GradeReport {
  GradeOutcome outcome = GradeOutcome::Error;
  std::vector<CaseResult> cases;             ///< every case when compiled, in the exercise's order
  std::vector<StudentCodeProblem> problems;  ///< Refused and CompileError: at the student's lines
  std::string compileLog;  ///< CompileError: the whole mapped log (errors outside the student's file too)
  bool timedOut = false;
  /// The verdict in words, one line: "passed all 4 cases", the first
  /// failing case's hint and the case ("fails when the object is scaled
  /// non-uniformly after a rotation: the normal needs ... (case 3, \"a
  /// non-uniform scale after a rotation\")"), "did not finish within 10 s:
  /// is there a loop that never ends?".
  std::string message;

  bool passed() const { return outcome == GradeOutcome::Passed; }
  /// The index of the first case that failed, or cases.size() if none.
  std::size_t firstFailing() const;
};

/// Checks `studentCode` (checkStudentCode: refused before anything is
/// compiled), then forks a child that creates its own EGL surfaceless
/// display and context, renders every case with the student's program and
/// the reference and sends the report back over a pipe (the JSON below); the
/// child is killed when over `options.timeLimitSeconds`, and dies with its
/// parent. The child never touches a context of the caller's: `lightlab
/// grade` has none when it forks, and the viewer's window keeps its own.
/// fork copies only the calling thread, so the child does nothing but this
/// and leaves with _exit. Blocks the caller until the report or the limit.
/// Never throws; every failure is in the report.
GradeReport gradeExercise(const Exercise& exercise, std::string_view studentCode, const GradeOptions& options = {});

/// What the child does, in this process (no fork, no time limit): for the
/// child and for tests. Needs no GL context current; creates its own.
GradeReport gradeExerciseInProcess(const Exercise& exercise, std::string_view studentCode,
                                   const GradeOptions& options = {});

/// The report as JSON (what `lightlab grade --json` prints and the child
/// sends), and back; nullopt for text that is not such a report.
std::string gradeReportToJson(const GradeReport& report, const Exercise& exercise);
std::optional<GradeReport> gradeReportFromJson(std::string_view json);

/// "passed", "failed", "refused", "compile-error", "timed-out", "error".
std::string_view outcomeName(GradeOutcome outcome);

}  // namespace lightlab

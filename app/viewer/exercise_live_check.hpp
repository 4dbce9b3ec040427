#pragma once

#include "viewer/exercise_grading.hpp"

#include <optional>
#include <string>

namespace lightlab {

/// The viewer's side of a student's edits, as a state machine with no
/// window, GL or process in it (tests/viewer drives it):
///
///   edited ──(a pause of kPauseSeconds in typing, or Ctrl+Enter)──▶ due
///   due ──start()──▶ checking (the grader's child process, off the UI thread)
///   checking ──finish(ran in time)──▶ drawn: this version is the one the view draws
///   checking ──finish(anything else)──▶ error shown, the last good version
///                                        stays on screen
///
/// Only a version that ran within the time limit is ever handed to the
/// viewer's own GL context, so an endless loop can hang the child, never the
/// viewer. One check runs at a time; what is typed meanwhile is checked next.
class ExerciseLiveCheck {
 public:
  static constexpr double kPauseSeconds = 0.5;

  enum class Phase {
    Idle,      ///< nothing typed since the last check ended (or nothing checked yet)
    Waiting,   ///< typed; checked after the pause
    Checking,  ///< a check is running
  };

  /// A new exercise: the work as it opens is checked at once.
  void reset(double now);
  /// The text changed at `now`.
  void edited(double now);
  /// Ctrl+Enter: check as soon as no check is running.
  void checkNow(double now);

  /// Whether a check should start now with the editor's text.
  bool due(double now) const;
  /// Seconds from `now` until due() (0: now); negative when nothing waits
  /// or a check runs (its end wakes the loop).
  double secondsToDue(double now) const;
  /// A check of `source` started.
  void start(std::string source);
  /// The running check ended.
  void finish(const ExerciseGradeResult& outcome);

  Phase phase() const;
  /// The version the view draws (the last one that ran in time), if any.
  const std::optional<std::string>& drawn() const { return m_drawn; }
  /// The last check's problem: compile errors, a time limit, a failure.
  /// Cleared when a version runs.
  const std::optional<ExerciseGradeResult>& problem() const { return m_problem; }
  /// The last check's result, whatever it was.
  const std::optional<ExerciseGradeResult>& last() const { return m_last; }
  /// The source whose check is running (or, after it ended, that ran last).
  const std::string& checkedSource() const { return m_checking; }
  /// The drawn version changed since the last call (the viewer rebuilds its program).
  bool takeDrawnChanged();

 private:
  std::optional<double> m_dueAt;  // typed: check at this time
  bool m_running = false;
  std::string m_checking;
  std::optional<std::string> m_drawn;
  std::optional<ExerciseGradeResult> m_problem;
  std::optional<ExerciseGradeResult> m_last;
  bool m_drawnChanged = false;
};

}  // namespace lightlab

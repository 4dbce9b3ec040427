#pragma once

#include "headless/exercise_grader.hpp"

#include <string>

namespace lightlab {

/// `lightlab grade EXERCISE STUDENT.glsl` as parsed from the command line.
struct GradeCommand {
  std::string exercise;  ///< "builtin:exercise-ID" or an exercise .json file
  std::string student;   ///< the student's file: their function (and helpers)
  bool json = false;     ///< the report as JSON on stdout instead of lines
  double timeLimit = kDefaultGradeTimeLimit;
};

/// Grades the student's file (exercise_grader.hpp) and prints one line per
/// test case and a summary on stdout (or the JSON report). Returns 0 when
/// every case passes; 1 when one fails, the code is refused or does not
/// compile (the errors at the student file's lines) or it did not finish in
/// time; 2 on bad usage: the exercise or the student's file cannot be read,
/// or the exercise file is not valid (its errors on stderr, with key paths);
/// 3 when grading itself failed (no GL context, the grading process crashed).
int runGradeCommand(const GradeCommand& command);

}  // namespace lightlab

#pragma once

// What a student's file may hold, checked before anything is compiled: GLSL
// functions (the one the exercise asks for and helpers of the student's
// own) and constants, nothing else. No preprocessor directive (an #include
// would read files through the shader assembler; #version, #extension,
// #line and #define change how everything after them compiles), no
// uniforms, ins, outs or other interface blocks, no main.

#include "lightlab/exercise.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// One problem in a student's file (or a compile error mapped to it).
struct StudentCodeProblem {
  int line = 0;  ///< 1-based line in the student's file, 0 when no line applies
  std::string message;
  /// "student.glsl:12: message" (no line: "student.glsl: message").
  std::string describe(std::string_view fileName) const;
  friend bool operator==(const StudentCodeProblem&, const StudentCodeProblem&) = default;
};

/// Every problem of `code` as the student's version of `seam`, in line
/// order; empty when the code may be compiled. Besides what may not be in
/// the file, it must define the seam's function with exactly its signature
/// (types and order of the parameters, the return type); a definition with
/// another signature, or none, is reported with the signature expected.
std::vector<StudentCodeProblem> checkStudentCode(std::string_view code, const ExerciseSeam& seam);

/// Compile errors for the student's file out of a compile log whose
/// locations read "FILE:LINE[:COL]: ..." (gl's mapCompileLog): the lines
/// that name `fileName`, with their line numbers and the rest as message.
std::vector<StudentCodeProblem> studentProblemsFromLog(std::string_view log, std::string_view fileName);

}  // namespace lightlab

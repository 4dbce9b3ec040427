#pragma once

// A student's function in place of the shipped one: the shader files as the
// renderer reads them, with the seam's shipped definition replaced by the
// student's code. Any SceneRenderer made from the returned source draws
// with the student's function in every program (per fragment, per vertex),
// and its compile logs name the student's file and line.

#include "lightlab/exercise.hpp"
#include "render/shader_source.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// `base` with the definition of `seam` in `seam.file` replaced by
/// `studentCode`, which the assembler inserts as its own file named
/// `studentFileName` (its own `#line 1 N`, so a compile error reads
/// "student.glsl:3:12: error: ..."; the shipped file's lines after it keep
/// their numbers), and with `seam.define` added to every stage.
///
/// The caller checks the code first (checkStudentCode: no preprocessor line
/// can reach the assembler). nullopt with `error` when the shipped file or
/// its definition of the seam is not found (shaders edited under the
/// exercise: the seam's signature in lighting.glsl/phong.vert changed).
std::optional<ShaderFileSource> exerciseShaderSource(const ShaderFileSource& base, const ExerciseSeam& seam,
                                                     std::string_view studentCode, std::string_view studentFileName,
                                                     std::string* error);

/// Where the shipped definition of `seam` sits in `fileText`: byte offsets
/// of its first character and one past its closing brace; nullopt when the
/// file has no definition with the seam's signature.
struct SeamDefinition {
  std::size_t begin = 0;
  std::size_t end = 0;
};
std::optional<SeamDefinition> findSeamDefinition(std::string_view fileText, const ExerciseSeam& seam);

}  // namespace lightlab

#pragma once

// A GL program made of shaders/ files: the renderer's side of building one
// (the files assembled with their defines), the GL side's compile and link
// (gl::Program) underneath.

#include "gl/program.hpp"
#include "render/shader_source.hpp"

#include <string>
#include <vector>

namespace lightlab {

/// What a program is made of: a vertex and a fragment file of shaders/ and
/// the feature defines both stages get.
struct ProgramDescription {
  std::string vertexFile;
  std::string fragmentFile;
  std::vector<std::string> defines;
};

/// Assembles both stages from `source` and builds them; on failure an empty
/// Program and `error` with the file names and lines of shaders/.
gl::Program buildProgram(const ShaderFileSource& source, const ProgramDescription& description, std::string* error);

}  // namespace lightlab

#pragma once

// A shader stage's source as glShaderSource takes it. Assembling one from
// shaders/ files is the renderer's business (render/shader_source.hpp); the
// GL wrappers only compile what they are given, and map the compiler's log
// back to the files.

#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// One shader stage ready for glShaderSource: the version line, the feature
/// defines, then each file behind its own `#line 1 N`, includes expanded in
/// place. `fileNames[N]` names source string N so compile logs can point at
/// the right file and line.
struct AssembledStage {
  std::string text;
  std::vector<std::string> fileNames;
};

/// Rewrites a GLSL compiler log so that Mesa's "N:L(C): error" prefixes (and
/// ANGLE's "ERROR: N:L:") read "file.glsl:L:C: error".
std::string mapCompileLog(std::string_view log, const std::vector<std::string>& fileNames);

}  // namespace lightlab

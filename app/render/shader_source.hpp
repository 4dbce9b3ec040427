#pragma once

#include "gl/shader_stage.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// Where shader files are read from: a folder on disk (development builds
/// and hot reload: the source tree's shaders/), or the copies embedded in the
/// binary. One call gives a file's text either way.
class ShaderFileSource {
 public:
  /// Embedded files only.
  ShaderFileSource() = default;
  /// Files from `folder`, falling back to the embedded copy for a file not there.
  explicit ShaderFileSource(std::filesystem::path folder) : m_folder(std::move(folder)) {}

  /// The default for this build: $LIGHTLAB_SHADER_DIR if set, else the
  /// source tree's shaders/ when the build was configured with
  /// LIGHTLAB_SHADERS_FROM_SOURCE, else embedded.
  static ShaderFileSource fromEnvironment();

  std::optional<std::string> read(std::string_view name) const;
  const std::optional<std::filesystem::path>& folder() const { return m_folder; }

  /// The same source with `name` read as `text` instead (a shader exercise:
  /// the shipped file with a student's function spliced in, and the
  /// student's own file; render/exercise_program.hpp).
  ShaderFileSource withFile(std::string name, std::string text) const;
  /// The same source with `define` added to every stage assembled from it,
  /// after the caller's own defines.
  ShaderFileSource withDefine(std::string define) const;
  const std::vector<std::string>& extraDefines() const { return m_defines; }

 private:
  std::optional<std::filesystem::path> m_folder;
  std::map<std::string, std::string, std::less<>> m_files;
  std::vector<std::string> m_defines;
};

/// The GLSL a stage is assembled for: desktop OpenGL 3.3 core, or OpenGL ES
/// 3.0 as WebGL2 runs it. The shader files are the same; only the preamble
/// differs (ES needs `#version 300 es` and default precisions, which must
/// come before any `#line`).
enum class GlslDialect { Core330, Es300 };

/// The dialect of this build's GL: Es300 in the browser build, else Core330.
GlslDialect buildGlslDialect();

struct StageAssemblyError {
  std::string message;
};

/// Assembles `mainFile` with `#include "x.glsl"` lines resolved through
/// `source`. Returns an error naming the file and line of a bad include.
std::optional<AssembledStage> assembleStage(const ShaderFileSource& source, std::string_view mainFile,
                                            const std::vector<std::string>& defines, std::string* error,
                                            GlslDialect dialect = buildGlslDialect());

}  // namespace lightlab

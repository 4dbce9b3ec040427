#pragma once

#include "gl/gl.hpp"
#include "gl/shader_stage.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace lightlab::gl {

/// A linked GL program. Move-only; deletes its program on destruction.
class Program {
 public:
  Program() = default;
  ~Program();
  Program(Program&& other) noexcept;
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  /// Compiles and links the two stages; on failure returns an empty
  /// Program and sets `error` to the log with the stages' file names and
  /// lines. The names say which stage failed.
  static Program build(const AssembledStage& vertex, std::string_view vertexName, const AssembledStage& fragment,
                       std::string_view fragmentName, std::string* error);

  bool valid() const { return m_id != 0; }
  GLuint id() const { return m_id; }
  void use() const { glUseProgram(m_id); }

  GLint location(std::string_view name) const;
  void set(std::string_view name, int v) const { glUniform1i(location(name), v); }
  void set(std::string_view name, float v) const { glUniform1f(location(name), v); }
  void set(std::string_view name, const glm::vec3& v) const;
  void set(std::string_view name, const glm::vec4& v) const;
  void set(std::string_view name, const glm::mat3& m) const;
  void set(std::string_view name, const glm::mat4& m) const;

 private:
  explicit Program(GLuint id) : m_id(id) {}
  GLuint m_id = 0;
  // Looked up by string_view without making a std::string (a uniform name
  // such as u_PointLights[0].position is past the short-string buffer): the
  // renderer sets some forty uniforms a draw and must not allocate for them.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view name) const { return std::hash<std::string_view>{}(name); }
  };
  mutable std::unordered_map<std::string, GLint, NameHash, std::equal_to<>> m_locations;
};

}  // namespace lightlab::gl

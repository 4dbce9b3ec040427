#include "gl/program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <utility>

namespace lightlab::gl {

namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
            : glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) {
    log.pop_back();
  }
  return log;
}

GLuint compileStage(GLenum kind, const AssembledStage& stage, std::string* error) {
  const GLuint shader = glCreateShader(kind);
  const char* text = stage.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    *error = mapCompileLog(infoLog(shader, false), stage.fileNames);
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

Program::~Program() {
  if (m_id != 0) {
    glDeleteProgram(m_id);
  }
}

Program::Program(Program&& other) noexcept
    : m_id(std::exchange(other.m_id, 0)), m_locations(std::move(other.m_locations)) {}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (m_id != 0) {
      glDeleteProgram(m_id);
    }
    m_id = std::exchange(other.m_id, 0);
    m_locations = std::move(other.m_locations);
  }
  return *this;
}

Program Program::build(const AssembledStage& vs, std::string_view vertexName, const AssembledStage& fs,
                       std::string_view fragmentName, std::string* error) {
  std::string problem;
  const GLuint vertex = compileStage(GL_VERTEX_SHADER, vs, &problem);
  if (vertex == 0) {
    *error = "vertex stage " + std::string(vertexName) + " failed to compile:\n" + problem;
    return {};
  }
  const GLuint fragment = compileStage(GL_FRAGMENT_SHADER, fs, &problem);
  if (fragment == 0) {
    glDeleteShader(vertex);
    *error = "fragment stage " + std::string(fragmentName) + " failed to compile:\n" + problem;
    return {};
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glBindAttribLocation(program, 0, "a_Position");
  glBindAttribLocation(program, 1, "a_Normal");
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    *error =
        std::string(vertexName) + " + " + std::string(fragmentName) + " failed to link:\n" + infoLog(program, true);
    glDeleteProgram(program);
    return {};
  }
  return Program(program);
}

GLint Program::location(std::string_view name) const {
  const auto it = m_locations.find(name);
  if (it != m_locations.end()) {
    return it->second;
  }
  std::string key(name);
  const GLint loc = glGetUniformLocation(m_id, key.c_str());
  m_locations.emplace(std::move(key), loc);
  return loc;
}

void Program::set(std::string_view name, const glm::vec3& v) const {
  glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::vec4& v) const {
  glUniform4fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::mat3& m) const {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(std::string_view name, const glm::mat4& m) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace lightlab::gl

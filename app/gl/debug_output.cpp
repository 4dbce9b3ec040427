#include "gl/debug_output.hpp"

#include "gl/gl.hpp"

#include <memory>

namespace lightlab::gl {

namespace {

struct DebugState {
  std::function<void(bool, const std::string&)> sink;
  int errors = 0;
};

// KHR_debug hands back a user pointer; the state lives as long as the process
// because the callback can fire until the context dies.
DebugState& state() {
  static DebugState s;
  return s;
}

#ifndef LIGHTLAB_GL_ES
void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* message,
                          const void* user) {
  (void)id;
  auto* s = static_cast<DebugState*>(const_cast<void*>(user));
  // Compile and link failures reach the user through Program::build, with
  // file names and lines; a shader being edited for hot reload is not a GL
  // error of LightLab's.
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION || source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
    return;
  }
  const bool isError = type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
  if (isError) {
    ++s->errors;
  }
  if (s->sink) {
    s->sink(isError, std::string(message, length > 0 ? static_cast<std::size_t>(length)
                                                     : std::char_traits<char>::length(message)));
  }
}

#endif

}  // namespace

bool enableDebugOutput(std::function<void(bool, const std::string&)> sink) {
#ifdef LIGHTLAB_GL_ES
  // WebGL2 has no KHR_debug; the browser's console reports GL errors itself.
  (void)sink;
  (void)state();
  return false;
#else
  if (!(epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))) {
    return false;
  }
  state().sink = std::move(sink);
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onMessage, &state());
  return true;
#endif
}

int debugErrorCount() {
  return state().errors;
}

}  // namespace lightlab::gl

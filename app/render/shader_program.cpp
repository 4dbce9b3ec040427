#include "render/shader_program.hpp"

namespace lightlab {

gl::Program buildProgram(const ShaderFileSource& source, const ProgramDescription& d, std::string* error) {
  std::string problem;
  const auto vs = assembleStage(source, d.vertexFile, d.defines, &problem);
  const auto fs = vs ? assembleStage(source, d.fragmentFile, d.defines, &problem) : std::nullopt;
  if (!vs || !fs) {
    *error = problem;
    return {};
  }
  return gl::Program::build(*vs, d.vertexFile, *fs, d.fragmentFile, error);
}

}  // namespace lightlab

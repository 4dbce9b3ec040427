#include "render/shader_constants.hpp"

namespace lightlab {

std::vector<std::string> shaderConstantDefines(const std::vector<std::string>& features) {
  std::vector<std::string> defines;
  defines.reserve(kShaderConstants.size() + features.size());
  for (const ShaderConstant& c : kShaderConstants) {
    defines.push_back(std::string(c.name) + " " + std::to_string(c.value));
  }
  defines.insert(defines.end(), features.begin(), features.end());
  return defines;
}

}  // namespace lightlab

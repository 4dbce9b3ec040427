#pragma once

#include "lightlab/shading.hpp"
#include "render/term_view.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// The integer a shader constant carries for an enum (LIGHTLAB_LIGHTING_MODEL,
/// LIGHTLAB_TERMS): the C++ enumerator's own value.
constexpr int shaderValue(LightingModel m) {
  return static_cast<int>(m);
}
constexpr int shaderValue(TermView t) {
  return static_cast<int>(t);
}

/// A name the shaders use for a C++ value.
struct ShaderConstant {
  std::string_view name;
  int value;
};

/// Every value the lighting shaders compare with, named once here and
/// handed to each stage as `#define NAME value` (see shaderConstantDefines),
/// so shaders/ never writes one of these integers itself.
inline constexpr std::array kShaderConstants{
    ShaderConstant{"LIGHTLAB_MODEL_PHONG", shaderValue(LightingModel::Phong)},
    ShaderConstant{"LIGHTLAB_MODEL_BLINN_PHONG", shaderValue(LightingModel::BlinnPhong)},
    ShaderConstant{"LIGHTLAB_TERM_ALL", shaderValue(TermView::All)},
    ShaderConstant{"LIGHTLAB_TERM_AMBIENT", shaderValue(TermView::Ambient)},
    ShaderConstant{"LIGHTLAB_TERM_DIFFUSE", shaderValue(TermView::Diffuse)},
    ShaderConstant{"LIGHTLAB_TERM_SPECULAR", shaderValue(TermView::Specular)},
    ShaderConstant{"LIGHTLAB_TERM_ATTENUATION", shaderValue(TermView::Attenuation)},
};

/// "NAME value" for each of kShaderConstants, followed by `features`: the
/// define list of a stage that includes lighting.glsl (assembleStage writes
/// each as `#define NAME value`).
std::vector<std::string> shaderConstantDefines(const std::vector<std::string>& features = {});

}  // namespace lightlab

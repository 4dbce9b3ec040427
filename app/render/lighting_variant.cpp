#include "render/lighting_variant.hpp"

#include "render/shader_constants.hpp"

#include <algorithm>

namespace lightlab {

static_assert(kMaxLights == 8, "shaders/lighting.glsl's shadePoint is written out for 8 lights");

namespace {

std::size_t usedLights(std::span<const Light> lights) {
  return std::min(lights.size(), kMaxLights);
}

const char* nameOf(TermView t) {
  switch (t) {
    case TermView::All: return "all terms";
    case TermView::Ambient: return "ambient";
    case TermView::Diffuse: return "diffuse";
    case TermView::Specular: return "specular";
    case TermView::Attenuation: return "attenuation";
  }
  return "?";
}

}  // namespace

LightingVariant lightingVariantFor(const LightingSettings& lighting, std::span<const Light> lights, TermView terms) {
  LightingVariant v;
  const auto used = lights.first(usedLights(lights));
  v.pointLights = static_cast<int>(
      std::count_if(used.begin(), used.end(), [](const Light& l) { return l.type == LightType::Point; }));
  v.directionalLights = static_cast<int>(used.size()) - v.pointLights;
  v.model = lighting.model;
  v.shading = lighting.shading;
  v.normalisation = lighting.normalisation;
  v.terms = terms;
  return v;
}

std::string describe(const LightingVariant& v) {
  std::string s = "points " + std::to_string(v.pointLights) + ", directional " + std::to_string(v.directionalLights);
  s += v.model == LightingModel::Phong ? ", phong" : ", blinn-phong";
  s += v.shading == ShadingMode::Vertex ? ", vertex" : ", fragment";
  s += v.normalisation == SpecularNormalisation::Energy ? ", energy" : ", unnormalised";
  s += std::string(", ") + nameOf(v.terms);
  return s;
}

std::vector<std::string> lightingDefines(const LightingVariant& v) {
  std::vector<std::string> own{
      "LIGHTLAB_POINT_LIGHTS " + std::to_string(v.pointLights),
      "LIGHTLAB_DIRECTIONAL_LIGHTS " + std::to_string(v.directionalLights),
      "LIGHTLAB_LIGHTING_MODEL " + std::to_string(shaderValue(v.model)),
      "LIGHTLAB_TERMS " + std::to_string(shaderValue(v.terms)),
  };
  if (v.normalisation == SpecularNormalisation::Energy) {
    own.emplace_back("LIGHTLAB_ENERGY_NORMALISED");
  }
  if (v.shading == ShadingMode::Vertex) {
    own.emplace_back("LIGHTLAB_PER_VERTEX");
  }
  return shaderConstantDefines(own);
}

std::vector<LightingVariant> likelyNextVariants(const LightingVariant& v) {
  std::vector<LightingVariant> next;
  const auto add = [&](LightingVariant n) {
    const int total = n.pointLights + n.directionalLights;
    if (n.pointLights < 0 || n.directionalLights < 0 || total > static_cast<int>(kMaxLights) || n == v ||
        std::find(next.begin(), next.end(), n) != next.end()) {
      return;
    }
    next.push_back(n);
  };
  const auto with = [&v](auto change) {
    LightingVariant n = v;
    change(n);
    return n;
  };
  // The panels' one-click switches first (and the Teach tools' splits draw both sides).
  add(with([](LightingVariant& n) {
    n.model = n.model == LightingModel::Phong ? LightingModel::BlinnPhong : LightingModel::Phong;
  }));
  add(with([](LightingVariant& n) {
    n.shading = n.shading == ShadingMode::Fragment ? ShadingMode::Vertex : ShadingMode::Fragment;
  }));
  // Then the light list: Add light makes a point light; a light removed; a type switched.
  add(with([](LightingVariant& n) { ++n.pointLights; }));
  add(with([](LightingVariant& n) { --n.pointLights; }));
  add(with([](LightingVariant& n) { --n.directionalLights; }));
  add(with([](LightingVariant& n) {
    --n.pointLights;
    ++n.directionalLights;
  }));
  add(with([](LightingVariant& n) {
    ++n.pointLights;
    --n.directionalLights;
  }));
  add(with([](LightingVariant& n) {
    n.normalisation =
        n.normalisation == SpecularNormalisation::None ? SpecularNormalisation::Energy : SpecularNormalisation::None;
  }));
  for (TermView t : {TermView::All, TermView::Ambient, TermView::Diffuse, TermView::Specular, TermView::Attenuation}) {
    add(with([t](LightingVariant& n) { n.terms = t; }));
  }
  return next;
}

LightUploadOrder lightUploadOrder(std::span<const Light> lights) {
  const auto used = static_cast<int>(usedLights(lights));
  LightUploadOrder order;
  for (LightType type : {LightType::Point, LightType::Directional}) {
    for (int i = 0; i < used; ++i) {
      if (lights[static_cast<std::size_t>(i)].type == type) {
        order.indices[order.count++] = i;
      }
    }
  }
  return order;
}

}  // namespace lightlab

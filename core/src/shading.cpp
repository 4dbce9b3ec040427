#include "lightlab/shading.hpp"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab {

namespace {

// Squared lengths below this are treated as zero vectors. Far below any
// length that a scene in sensible units produces, far above float denormals.
constexpr float kZeroLengthSquared = 1e-20f;

float angleDeg(float cosine) {
  return glm::degrees(std::acos(std::clamp(cosine, -1.0f, 1.0f)));
}

// s^α with the contract's conventions: s^0 = 1 (so α = 0 is a flat lobe, not
// GLSL's undefined pow(0, 0)), and 0^α = 0 for α > 0.
float specularPower(float s, float alpha) {
  if (alpha <= 0.0f) {
    return 1.0f;
  }
  return s > 0.0f ? std::pow(s, alpha) : 0.0f;
}

float normalisationFactor(const ShadingInputs& in) {
  return specularScaleFor(in.model, in.normalisation, in.material->shininess);
}

LightContribution contributionOf(const ShadingInputs& in, const Light& light, const glm::vec3& p, const glm::vec3& n,
                                 const glm::vec3& v, float specularScale) {
  const Material& mat = *in.material;
  LightContribution c;
  if (light.type == LightType::Point) {
    const glm::vec3 toLight = light.position - p;
    c.distance = glm::length(toLight);
    c.l = safeNormalize(toLight);
    c.attenuation = attenuationFactor(light, c.distance);
  } else {
    c.l = safeNormalize(light.direction);
    c.attenuation = 1.0f;
  }
  c.nDotL = glm::dot(n, c.l);
  c.r = 2.0f * c.nDotL * n - c.l;
  c.rDotV = glm::dot(c.r, v);
  c.h = safeNormalize(c.l + v);
  c.nDotH = glm::dot(n, c.h);
  c.specularBase = std::max(in.model == LightingModel::Phong ? c.rDotV : c.nDotH, 0.0f);
  c.specularPower = c.nDotL > 0.0f ? specularPower(c.specularBase, mat.shininess) : 0.0f;

  c.ambient = mat.ka * light.ambient;
  c.diffuse = c.attenuation * (mat.kd * light.diffuse * std::max(c.nDotL, 0.0f));
  c.specular = c.attenuation * (mat.ks * light.specular * (c.specularPower * specularScale));
  return c;
}

}  // namespace

float specularScaleFor(LightingModel model, SpecularNormalisation normalisation, float alpha) {
  switch (normalisation) {
    case SpecularNormalisation::None: return 1.0f;
    case SpecularNormalisation::Energy:
      return model == LightingModel::Phong ? (alpha + 2.0f) / (2.0f * std::numbers::pi_v<float>)
                                           : (alpha + 8.0f) / (8.0f * std::numbers::pi_v<float>);
  }
  return 1.0f;
}

glm::vec3 safeNormalize(const glm::vec3& v) {
  const float len2 = glm::dot(v, v);
  return len2 > kZeroLengthSquared ? v * (1.0f / std::sqrt(len2)) : glm::vec3(0.0f);
}

unsigned char toUnorm8(float c) {
  const float clamped = std::clamp(c, 0.0f, 1.0f);
  return static_cast<unsigned char>(std::lround(255.0f * clamped));
}

float LightContribution::angleRVDeg() const {
  return angleDeg(rDotV);
}
float LightContribution::angleNHDeg() const {
  return angleDeg(nDotH);
}
float LightContribution::angleNLDeg() const {
  return angleDeg(nDotL);
}

ShadingResult shade(const ShadingInputs& inputs, const glm::vec3& p, const glm::vec3& normal) {
  ShadingResult result;
  result.n = safeNormalize(normal);
  result.v = safeNormalize(inputs.eye - p);
  const float specularScale = normalisationFactor(inputs);
  result.lightCount = std::min(inputs.lights.size(), kMaxLights);
  for (std::size_t i = 0; i < result.lightCount; ++i) {
    result.lights[i] = contributionOf(inputs, inputs.lights[i], p, result.n, result.v, specularScale);
    result.unclamped += result.lights[i].total();
  }
  result.colour = glm::clamp(result.unclamped, 0.0f, 1.0f);
  return result;
}

glm::vec3 shadeColour(const ShadingInputs& inputs, const glm::vec3& p, const glm::vec3& normal) {
  const glm::vec3 n = safeNormalize(normal);
  const glm::vec3 v = safeNormalize(inputs.eye - p);
  const float specularScale = normalisationFactor(inputs);
  const std::size_t count = std::min(inputs.lights.size(), kMaxLights);
  glm::vec3 sum(0.0f);
  for (std::size_t i = 0; i < count; ++i) {
    sum += contributionOf(inputs, inputs.lights[i], p, n, v, specularScale).total();
  }
  return glm::clamp(sum, 0.0f, 1.0f);
}

}  // namespace lightlab

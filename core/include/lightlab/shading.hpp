#pragma once

#include "lightlab/light.hpp"
#include "lightlab/material.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <span>

namespace lightlab {

enum class LightingModel { Phong, BlinnPhong };
enum class ShadingMode { Fragment, Vertex };

/// Optional energy normalisation of the specular lobe. The slides' equation
/// (and the default) is None; the others scale the specular term so a
/// sharper highlight gets brighter, as energy conservation asks.
enum class SpecularNormalisation {
  None,    ///< ks·Ls·s^α, the slides' equation
  Energy,  ///< × (α+2)/(2π) for Phong, × (α+8)/(8π) for Blinn-Phong
};

inline constexpr std::size_t kMaxLights = 8;

/// Everything that went into one light's contribution at a point: the terms
/// of the equation and the vectors and angles the slides draw.
struct LightContribution {
  glm::vec3 l{0.0f};           ///< unit vector towards the light (0 when undefined)
  glm::vec3 r{0.0f};           ///< Phong's reflection of l about n: 2(n·l)n − l
  glm::vec3 h{0.0f};           ///< Blinn-Phong's halfway vector normalize(l + v)
  float distance = 0.0f;       ///< d, point lights only (0 for directional)
  float attenuation = 1.0f;    ///< 1/(a + b·d + c·d²), 1 for directional
  float nDotL = 0.0f;          ///< n·l, unclamped
  float rDotV = 0.0f;          ///< r·v, unclamped
  float nDotH = 0.0f;          ///< n·h, unclamped
  float specularBase = 0.0f;   ///< s: max(r·v,0) or max(n·h,0) for the model in use
  float specularPower = 0.0f;  ///< s^α where n·l > 0, else 0
  glm::vec3 ambient{0.0f};     ///< ka·La
  glm::vec3 diffuse{0.0f};     ///< att·kd·Ld·max(n·l,0)
  glm::vec3 specular{0.0f};    ///< att·ks·Ls·s^α (× normalisation)
  glm::vec3 total() const { return ambient + diffuse + specular; }
  /// Angles in degrees: between r and v (Phong's θ... the slides' φ), between n
  /// and h (ψ), and between n and l.
  float angleRVDeg() const;
  float angleNHDeg() const;
  float angleNLDeg() const;
};

/// The colour at a point with its breakdown per light.
struct ShadingResult {
  glm::vec3 n{0.0f};  ///< unit surface normal used (0 when degenerate)
  glm::vec3 v{0.0f};  ///< unit vector to the eye (0 when eye is on the point)
  glm::vec3 unclamped{0.0f};
  glm::vec3 colour{0.0f};  ///< clamped to [0,1]
  std::array<LightContribution, kMaxLights> lights{};
  std::size_t lightCount = 0;
};

struct ShadingInputs {
  LightingModel model = LightingModel::Phong;
  SpecularNormalisation normalisation = SpecularNormalisation::None;
  const Material* material = nullptr;
  std::span<const Light> lights;  ///< at most kMaxLights are used
  glm::vec3 eye{0.0f};
};

/// The contract's equation at world point `p` with (not necessarily unit)
/// world normal `normal`. Never produces NaN: a zero normal, the eye on the
/// point or a light at the point give zero for the terms that need them.
ShadingResult shade(const ShadingInputs& inputs, const glm::vec3& p, const glm::vec3& normal);

/// Only the clamped colour: the same arithmetic without the breakdown, for
/// per-pixel loops.
glm::vec3 shadeColour(const ShadingInputs& inputs, const glm::vec3& p, const glm::vec3& normal);

/// The factor the specular term is multiplied by: 1 for None, else the
/// energy normalisation for `model` at exponent `alpha`.
float specularScaleFor(LightingModel model, SpecularNormalisation normalisation, float alpha);

/// normalize(v), or 0 for a (near-)zero vector instead of NaN. The shaders use
/// the same rule.
glm::vec3 safeNormalize(const glm::vec3& v);

/// The 8-bit value the contract writes for channel value c: round(255·clamp(c)).
unsigned char toUnorm8(float c);

}  // namespace lightlab

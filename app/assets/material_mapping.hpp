#pragma once

#include "lightlab/material.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace lightlab::assets {

/// A glTF metallic-roughness material's numbers, as far as LightLab uses them.
struct PbrParameters {
  glm::vec3 baseColor{1.0f};  ///< baseColorFactor.rgb (× the texture's average colour)
  float metallic = 1.0f;
  float roughness = 1.0f;
};

/// The lecture's material for a glTF one (docs/gltf.md):
///   kd = ka = baseColor;
///   ks = mix(0.04, baseColor, metallic) (the Fresnel reflectance at normal
///        incidence F0 of the metallic-roughness model: 4 % grey for
///        dielectrics, the base colour for metals);
///   shininess = 2 / roughness⁴ − 2 (the Blinn-Phong exponent whose lobe
///        matches a GGX lobe of that roughness, Walter et al. 2007), clamped
///        to [1, 10000].
/// Inputs are clamped to [0, 1] first; NaN counts as 0.
Material phongFromPbr(const PbrParameters& pbr);

/// Average RGB (in [0,1], the stored 8-bit values as they are displayed, no
/// sRGB decoding, since LightLab does none) of an encoded PNG/JPEG image.
/// nullopt with a reason when it cannot be decoded or is larger than
/// maxSize × maxSize pixels (checked from the header before decoding).
std::optional<glm::vec3> averageImageColour(std::span<const std::uint8_t> encoded, int maxSize, std::string* why);

}  // namespace lightlab::assets

#pragma once

#include "lightlab/material.hpp"

#include <span>
#include <string_view>

namespace lightlab {

/// A starting point for a material, as the lecture describes them: what the
/// preset does with the object's current colour, and the specular part.
struct MaterialPreset {
  std::string_view name;
  std::string_view description;
  float diffuseScale;  ///< kd = colour × this (colour = the current kd)
  float ambientScale;  ///< ka = colour × this
  float specular;      ///< ks grey level (tinted by the colour when metallic)
  bool metallic;       ///< ks takes the object's colour (metals tint their highlight)
  float shininess;     ///< α
};

std::span<const MaterialPreset> materialPresets();

/// The material with `preset` applied, keeping `current`'s colour.
Material applyPreset(const Material& current, const MaterialPreset& preset);

}  // namespace lightlab

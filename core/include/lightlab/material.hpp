#pragma once

#include "lightlab/parameters.hpp"

#include <glm/vec3.hpp>

namespace lightlab {

/// The lecture's material: reflection coefficients per RGB channel and the
/// specular exponent α. Each coefficient component lies in [0,1]; α in
/// [0, 10000] (parameters.hpp holds the ranges and defaults as data).
struct Material {
  glm::vec3 ka{parameters::kReflectance.defaultValue};    ///< ambient reflection
  glm::vec3 kd{parameters::kReflectance.defaultValue};    ///< diffuse reflection
  glm::vec3 ks{1.0f};                                     ///< specular reflection
  float shininess = parameters::kShininess.defaultValue;  ///< α in (r·v)^α or (n·h)^α

  friend bool operator==(const Material&, const Material&) = default;
};

}  // namespace lightlab

#pragma once

#include <glm/vec3.hpp>

namespace lightlab {

/// The lecture's material: reflection coefficients per RGB channel and the
/// specular exponent α. Each coefficient component lies in [0,1]; α in
/// [0, 10000] (see parameters.hpp for the ranges as data).
struct Material {
  glm::vec3 ka{0.8f};       ///< ambient reflection
  glm::vec3 kd{0.8f};       ///< diffuse reflection
  glm::vec3 ks{1.0f};       ///< specular reflection
  float shininess = 32.0f;  ///< α in (r·v)^α or (n·h)^α

  friend bool operator==(const Material&, const Material&) = default;
};

}  // namespace lightlab

#pragma once

#include <glm/vec3.hpp>

namespace lightlab {

enum class LightType { Point, Directional };

/// A light of the contract. A point light uses `position` (world space) and
/// `attenuation`; a directional light uses `direction`, which points from the
/// surface *towards* the light (the slides' u_LightDirection).
struct Light {
  LightType type = LightType::Point;
  glm::vec3 position{0.0f, 3.0f, 4.0f};
  glm::vec3 direction{0.0f, 3.0f, 4.0f};
  glm::vec3 ambient{0.2f};                  ///< L_a
  glm::vec3 diffuse{1.0f};                  ///< L_d
  glm::vec3 specular{1.0f};                 ///< L_s
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  ///< [a, b, c] of 1/(a + b·d + c·d²)

  /// Equal in meaning: a point light's direction and a directional light's
  /// position and attenuation take no part in the equation and are not
  /// saved, so they do not count (a light switched between types and back
  /// in the viewer, then saved and loaded, compares equal).
  friend bool operator==(const Light& a, const Light& b);
};

/// 1/(a + b·d + c·d²) for a point light, 1 for a directional one.
/// A denominator that is not positive (all-zero coefficients, which scene
/// validation rejects) yields 0 rather than infinity, so no NaN can follow.
float attenuationFactor(const Light& light, float distance);

}  // namespace lightlab

#include "lightlab/light.hpp"

namespace lightlab {

bool operator==(const Light& a, const Light& b) {
  if (a.type != b.type || a.ambient != b.ambient || a.diffuse != b.diffuse || a.specular != b.specular) {
    return false;
  }
  return a.type == LightType::Point ? a.position == b.position && a.attenuation == b.attenuation
                                    : a.direction == b.direction;
}

float attenuationFactor(const Light& light, float distance) {
  if (light.type == LightType::Directional) {
    return 1.0f;
  }
  const glm::vec3& k = light.attenuation;
  const float denominator = k.x + k.y * distance + k.z * distance * distance;
  return denominator > 0.0f ? 1.0f / denominator : 0.0f;
}

}  // namespace lightlab

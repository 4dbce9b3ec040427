#include "lightlab/light.hpp"

namespace lightlab {

float attenuationFactor(const Light& light, float distance) {
  if (light.type == LightType::Directional) {
    return 1.0f;
  }
  const glm::vec3& k = light.attenuation;
  const float denominator = k.x + k.y * distance + k.z * distance * distance;
  return denominator > 0.0f ? 1.0f / denominator : 0.0f;
}

}  // namespace lightlab

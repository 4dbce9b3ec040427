#include "lightlab/orbit.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace lightlab {

float orbitAngle(int frame, int frameCount) {
  if (frameCount <= 0) {
    return 0.0f;
  }
  return glm::two_pi<float>() * static_cast<float>(frame) / static_cast<float>(frameCount);
}

glm::vec3 orbitAbout(const glm::vec3& point, const glm::vec3& centre, const glm::vec3& axis, float angle) {
  const float len = glm::length(axis);
  if (!(len > 0.0f)) {
    return point;
  }
  // Rodrigues' rotation of the offset from the centre: the part along the
  // axis (the height) stays, the part across it turns in its plane.
  const glm::vec3 k = axis / len;
  const glm::vec3 v = point - centre;
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  const glm::vec3 turned = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
  return centre + turned;
}

}  // namespace lightlab

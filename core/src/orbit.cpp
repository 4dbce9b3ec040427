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
  // The offset from the centre split into its part along the axis (the
  // height, kept as it is, so it comes back exactly) and the part across
  // it, which turns in its plane (Rodrigues' rotation).
  const glm::vec3 k = axis / len;
  const glm::vec3 v = point - centre;
  const glm::vec3 along = k * glm::dot(k, v);
  const glm::vec3 across = v - along;
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  return centre + along + across * c + glm::cross(k, across) * s;
}

}  // namespace lightlab

#include "viewer/light_picking.hpp"

#include "render/scene_renderer.hpp"

#include <glm/geometric.hpp>

#include <limits>

namespace lightlab {

std::optional<int> pickLightMarker(std::span<const Light> lights, const Camera& camera, const Viewport& viewport,
                                   glm::vec2 windowPos, float minPickRadiusPx) {
  std::optional<int> best;
  float bestDepth = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const LightMarker marker = lightMarkerFor(lights[i], camera);
    const glm::vec3 centre = project(camera, viewport, marker.position);
    if (centre.z < 0.0f || centre.z > 1.0f) {
      continue;  // behind the eye or beyond far
    }
    // The radius on screen: project a point one radius away sideways.
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    glm::vec3 side = glm::cross(forward, camera.up);
    side = glm::length(side) > 1e-6f ? glm::normalize(side) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 edge = project(camera, viewport, marker.position + side * marker.radius);
    const float radiusPx = std::max(glm::length(glm::vec2(edge) - glm::vec2(centre)), minPickRadiusPx);
    if (glm::length(glm::vec2(centre) - windowPos) <= radiusPx && centre.z < bestDepth) {
      best = static_cast<int>(i);
      bestDepth = centre.z;
    }
  }
  return best;
}

float lightMarkerDepth(const Light& light, const Camera& camera, const Viewport& viewport) {
  return project(camera, viewport, lightMarkerFor(light, camera).position).z;
}

Light dragLightMarker(const Light& light, const Camera& camera, const Viewport& viewport, glm::vec2 windowPos,
                      float depth01) {
  Light moved = light;
  const glm::vec3 p = unproject(camera, viewport, windowPos, depth01);
  if (light.type == LightType::Point) {
    moved.position = p;
  } else {
    const glm::vec3 towards = p - camera.target;
    if (glm::length(towards) > 1e-6f) {
      moved.direction = glm::normalize(towards) * glm::length(light.direction);
    }
  }
  return moved;
}

}  // namespace lightlab

#include "viewer/light_nudge.hpp"

#include <glm/geometric.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <glm/trigonometric.hpp>

namespace lightlab {

namespace {
constexpr float kStepOfCameraDistance = 0.05f;
constexpr float kTurnDeg = 5.0f;
}  // namespace

Light nudgeLight(const Light& light, const Camera& camera, LightNudge nudge) {
  const glm::vec3 toTarget = camera.target - camera.eye;
  const float distance = glm::length(toTarget);
  const glm::vec3 cross = glm::cross(toTarget, camera.up);
  if (distance < 1e-6f || glm::length(cross) < 1e-6f) {
    return light;  // no view axes to move along
  }
  const glm::vec3 forward = toTarget / distance;
  const glm::vec3 right = glm::normalize(cross);
  const glm::vec3 up = glm::cross(right, forward);
  Light moved = light;
  if (light.type == LightType::Point) {
    glm::vec3 axis(0.0f);
    switch (nudge) {
      case LightNudge::Left: axis = -right; break;
      case LightNudge::Right: axis = right; break;
      case LightNudge::Up: axis = up; break;
      case LightNudge::Down: axis = -up; break;
      case LightNudge::Nearer: axis = -forward; break;
      case LightNudge::Farther: axis = forward; break;
    }
    moved.position += axis * (kStepOfCameraDistance * distance);
    return moved;
  }
  // The direction points towards the light: turning it right moves the
  // light's marker to the right, as dragging the marker does.
  const float turn = glm::radians(kTurnDeg);
  switch (nudge) {
    case LightNudge::Left: moved.direction = glm::rotate(light.direction, -turn, up); break;
    case LightNudge::Right: moved.direction = glm::rotate(light.direction, turn, up); break;
    case LightNudge::Up: moved.direction = glm::rotate(light.direction, -turn, right); break;
    case LightNudge::Down: moved.direction = glm::rotate(light.direction, turn, right); break;
    case LightNudge::Nearer:
    case LightNudge::Farther: break;
  }
  return moved;
}

}  // namespace lightlab

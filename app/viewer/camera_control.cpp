#include "viewer/camera_control.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightlab::camera_control {

namespace {
// Closest the view direction may come to `up` before orbiting stops.
constexpr float kPoleMarginRad = 0.02f;
constexpr float kMinDistance = 1e-3f;
}  // namespace

Camera orbit(const Camera& camera, glm::vec2 deltaPixels, const Viewport& viewport) {
  Camera c = camera;
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 offset = camera.eye - camera.target;
  const float distance = glm::length(offset);
  if (distance < kMinDistance) {
    return c;
  }
  const float radiansPerPixel = glm::pi<float>() / static_cast<float>(std::max(viewport.height, 1));
  // Horizontal motion: about the up axis. Dragging right turns the object right.
  offset = glm::rotate(offset, -deltaPixels.x * radiansPerPixel, up);
  // Vertical motion: about the view's right axis, clamped short of the poles.
  const glm::vec3 dir = offset / distance;
  const float polar = std::acos(std::clamp(glm::dot(dir, up), -1.0f, 1.0f));
  const float wanted = polar - deltaPixels.y * radiansPerPixel;
  const float clamped = std::clamp(wanted, kPoleMarginRad, glm::pi<float>() - kPoleMarginRad);
  glm::vec3 right = glm::cross(up, dir);
  if (glm::length(right) > 1e-6f) {
    right = glm::normalize(right);
    offset = glm::rotate(offset, polar - clamped, right);
  }
  c.eye = camera.target + glm::normalize(offset) * distance;
  c.frame = false;
  return c;
}

Camera orbitByDegrees(const Camera& camera, float yawDeg, float pitchDeg) {
  // orbit() turns π per view height: on a view 180 pixels high, a pixel is a degree.
  return orbit(camera, glm::vec2(yawDeg, pitchDeg), Viewport{180, 180});
}

Camera pan(const Camera& camera, glm::vec2 deltaPixels, const Viewport& viewport) {
  Camera c = camera;
  const glm::vec3 forward = camera.target - camera.eye;
  const float distance = glm::length(forward);
  if (distance < kMinDistance) {
    return c;
  }
  const glm::vec3 f = forward / distance;
  glm::vec3 right = glm::cross(f, camera.up);
  if (glm::length(right) < 1e-6f) {
    return c;
  }
  right = glm::normalize(right);
  const glm::vec3 up = glm::cross(right, f);
  // World units per pixel at the target's depth.
  const float worldPerPixel = 2.0f * distance * std::tan(glm::radians(camera.fovyDeg) * 0.5f) /
                              static_cast<float>(std::max(viewport.height, 1));
  const glm::vec3 move = (-deltaPixels.x * right + deltaPixels.y * up) * worldPerPixel;
  c.eye += move;
  c.target += move;
  c.frame = false;
  return c;
}

Camera zoom(const Camera& camera, float wheelSteps) {
  Camera c = camera;
  const glm::vec3 offset = camera.eye - camera.target;
  const float distance = glm::length(offset);
  if (distance < kMinDistance) {
    return c;
  }
  const float next = std::max(distance * std::pow(0.9f, wheelSteps), kMinDistance * 2.0f);
  c.eye = camera.target + offset * (next / distance);
  // Keep the target between near and far whatever the model's size (a framed
  // 1 cm model has near and far of a few cm): they follow the distance when
  // the target would leave their bracket.
  const float ratio = next / distance;
  if (next > 0.8f * camera.farPlane || next < 1.25f * camera.nearPlane) {
    c.nearPlane = camera.nearPlane * ratio;
    c.farPlane = camera.farPlane * ratio;
  }
  c.frame = false;
  return c;
}

}  // namespace lightlab::camera_control

#include "lightlab/camera.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightlab {

void Aabb::include(const glm::vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Aabb::include(const Aabb& other) {
  if (!other.empty()) {
    include(other.min);
    include(other.max);
  }
}

Aabb Aabb::transformed(const glm::mat4& m) const {
  Aabb out;
  if (empty()) {
    return out;
  }
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? max.x : min.x, (corner & 2) ? max.y : min.y, (corner & 4) ? max.z : min.z);
    out.include(glm::vec3(m * glm::vec4(p, 1.0f)));
  }
  return out;
}

glm::mat4 viewMatrix(const Camera& camera) {
  return glm::lookAt(camera.eye, camera.target, camera.up);
}

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
  return glm::perspective(glm::radians(camera.fovyDeg), aspect, camera.nearPlane, camera.farPlane);
}

Camera framedOn(const Camera& camera, const Aabb& bounds, float aspect) {
  if (bounds.empty()) {
    return camera;
  }
  Camera out = camera;
  glm::vec3 forward = camera.target - camera.eye;
  forward = glm::dot(forward, forward) > 0.0f ? glm::normalize(forward) : glm::vec3(0, 0, -1);

  // A point-sized box still gets a usable, finite view.
  const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
  const float halfFovY = 0.5f * glm::radians(camera.fovyDeg);
  const float halfFovX = std::atan(std::tan(halfFovY) * aspect);
  const float halfFov = std::min(halfFovY, halfFovX);
  const float distance = radius / std::sin(halfFov);

  out.target = bounds.centre();
  out.eye = out.target - forward * distance;
  // near/far bracket the bounding sphere with some room, so orbiting and
  // zooming a little does not clip.
  out.nearPlane = std::max(distance - 2.0f * radius, distance * 0.01f);
  out.farPlane = distance + 4.0f * radius;
  out.frame = false;
  return out;
}

namespace {
glm::vec2 toNdc(const Viewport& viewport, glm::vec2 windowPos) {
  return {2.0f * windowPos.x / static_cast<float>(viewport.width) - 1.0f,
          1.0f - 2.0f * windowPos.y / static_cast<float>(viewport.height)};
}
}  // namespace

Ray rayThroughPixel(const Camera& camera, const Viewport& viewport, glm::vec2 windowPos) {
  // Built from the camera basis rather than by inverting P·V: fewer roundings,
  // so CPU reference rays meet the rasteriser's pixel centres closely.
  const glm::vec2 ndc = toNdc(viewport, windowPos);
  const float tanHalf = std::tan(0.5f * glm::radians(camera.fovyDeg));
  const glm::vec3 f = glm::normalize(camera.target - camera.eye);
  const glm::vec3 s = glm::normalize(glm::cross(f, camera.up));
  const glm::vec3 u = glm::cross(s, f);
  const glm::vec3 dir = f + s * (ndc.x * tanHalf * viewport.aspect()) + u * (ndc.y * tanHalf);
  return Ray{camera.eye, glm::normalize(dir)};
}

glm::vec3 unproject(const Camera& camera, const Viewport& viewport, glm::vec2 windowPos, float depth01) {
  const glm::vec2 ndc = toNdc(viewport, windowPos);
  const glm::mat4 inv = glm::inverse(projectionMatrix(camera, viewport.aspect()) * viewMatrix(camera));
  const glm::vec4 world = inv * glm::vec4(ndc, 2.0f * depth01 - 1.0f, 1.0f);
  return glm::vec3(world) / world.w;
}

glm::vec3 project(const Camera& camera, const Viewport& viewport, const glm::vec3& world) {
  const glm::vec4 clip = projectionMatrix(camera, viewport.aspect()) * viewMatrix(camera) * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * static_cast<float>(viewport.width),
          (1.0f - ndc.y) * 0.5f * static_cast<float>(viewport.height), (ndc.z + 1.0f) * 0.5f};
}

}  // namespace lightlab

#pragma once

#include "lightlab/parameters.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightlab {

/// An axis-aligned box; empty when min > max on any axis.
struct Aabb {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void include(const glm::vec3& p);
  void include(const Aabb& other);
  glm::vec3 centre() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
  /// The box of this one's eight corners carried through `m`.
  Aabb transformed(const glm::mat4& m) const;
  friend bool operator==(const Aabb&, const Aabb&) = default;
};

/// The slides' camera: setPerspective(fovy, aspect, near, far) and
/// lookAt(eye, target, up). Right-handed, OpenGL clip space (z in [-1,1]);
/// the same matrices as glm::perspective and glm::lookAt.
struct Camera {
  glm::vec3 eye{-7.0f, 2.5f, 6.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovyDeg = parameters::kFovyDeg.defaultValue;
  float nearPlane = 1.0f;
  float farPlane = 100.0f;
  /// Contract's "frame": fit target/eye/near/far to the objects' world bounds
  /// when the scene is prepared for drawing (see framedOn).
  bool frame = false;

  friend bool operator==(const Camera&, const Camera&) = default;
};

glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

/// The camera moved to frame `bounds`: the target goes to the box centre, the
/// eye keeps its view direction and backs off until the bounding sphere fits
/// the narrower of the two fields of view, and near/far hug the sphere. Any
/// model size (millimetres or kilometres) lands in view. Returns `camera`
/// unchanged for an empty box.
Camera framedOn(const Camera& camera, const Aabb& bounds, float aspect);

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< unit length
};

/// Window coordinates in pixels: x to the right, y *down* from the top-left
/// corner, as mouse events report them. The centre of pixel (i, j) is
/// (i + 0.5, j + 0.5).
struct Viewport {
  int width = 1;
  int height = 1;
  float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
};

/// The world-space ray from the eye through window point `windowPos`.
Ray rayThroughPixel(const Camera& camera, const Viewport& viewport, glm::vec2 windowPos);

/// The world point that lands at `windowPos` with window depth `depth01`
/// (0 = near plane, 1 = far plane, as glReadPixels of the depth buffer gives).
glm::vec3 unproject(const Camera& camera, const Viewport& viewport, glm::vec2 windowPos, float depth01);

/// Where a world point lands in window coordinates (y down) and its window
/// depth in [0,1]; z < 0 or > 1 means outside the depth range.
glm::vec3 project(const Camera& camera, const Viewport& viewport, const glm::vec3& world);

}  // namespace lightlab

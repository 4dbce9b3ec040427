#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/mesh.hpp"
#include "render/shader_source.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lightlab {

/// An arrow in world space, e.g. one of the probe's n, l, v, r, h.
struct OverlayArrow {
  glm::vec3 from{0.0f};
  glm::vec3 to{0.0f};
  glm::vec4 colour{1.0f};
};

/// The triangles (three points each) of a flat arrow from `arrow.from` to
/// `arrow.to` that faces `eye`: a shaft `halfWidth` either side of the axis
/// and a head `headLength` long, three times as wide. Empty for a zero-length
/// arrow or one that points straight at the eye (it has no visible side).
std::vector<glm::vec3> arrowTriangles(const OverlayArrow& arrow, const glm::vec3& eye, float halfWidth,
                                      float headLength);

/// A point on a mesh and its object-space unit normal: where the
/// normal-matrix lesson draws one normal.
struct NormalSample {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

/// How many normals the lesson draws per scene at most: enough to see the
/// field of directions, few enough to read each line on a projector.
inline constexpr std::size_t kMaxNormalLines = 300;

/// An even sample of at most `maxCount` of `mesh`'s vertex normals (or, with
/// `faces`, of its triangles' face normals at their centroids), whatever
/// the tessellation: the mesh's box is cut into cubes of one size, chosen
/// so that about `maxCount` of them hold a point, and each such cube gives
/// the point nearest its centre. Points spread evenly over the surface, so
/// a 256×128 sphere and a 1M-vertex model give a readable few hundred; the
/// same mesh always gives the same sample (nothing random, so the lines
/// hold still from frame to frame). All points when there are no more than
/// `maxCount`. Degenerate triangles give no face normal.
std::vector<NormalSample> sampleNormals(const TriangleMesh& mesh, std::size_t maxCount, bool faces);

/// Draws unlit lines and arrows over a rendered scene with shaders/flat_color:
/// the vector probe's arrows, the normal-matrix lesson's normals. Needs a
/// current GL 3.3 core context; draws into the bound framebuffer with the
/// viewport the caller set.
class OverlayRenderer {
 public:
  static std::unique_ptr<OverlayRenderer> create(const ShaderFileSource& shaders, std::string* error);
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  /// `segments` holds pairs of world points, each pair one 1-pixel line.
  /// With `depthTest` the lines hide behind the scene drawn before.
  void drawLines(const glm::mat4& viewProjection, std::span<const glm::vec3> segments, const glm::vec4& colour,
                 bool depthTest);

  /// Arrows `widthPx` wide on screen, drawn on top of everything so none
  /// hides inside the surface it starts on.
  void drawArrows(const Camera& camera, Viewport viewport, std::span<const OverlayArrow> arrows, float widthPx);

 private:
  OverlayRenderer();
  void drawPositions(std::span<const glm::vec3> positions, unsigned int primitive);
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab

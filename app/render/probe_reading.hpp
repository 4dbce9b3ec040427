#pragma once

// What the vector probe knows about one surface point: plain data, no GL and
// no meshes, so the panels can show it (ui/) and tests can check it.

#include "lightlab/shading.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

/// A point fixed on an object's surface: a triangle of one of its mesh parts
/// and barycentric weights in it. It stays on the same material point however
/// the object moves, turns or scales.
struct SurfaceAnchor {
  std::size_t object = 0;
  std::size_t part = 0;
  std::string partKey;  ///< the mesh the triangle belongs to
  std::uint32_t triangle = 0;
  glm::vec3 barycentric{1.0f / 3.0f};
  /// The point in the part's object space: where followSurface() looks for
  /// it again when the mesh under it is retessellated or replaced.
  glm::vec3 partPosition{0.0f};
  friend bool operator==(const SurfaceAnchor&, const SurfaceAnchor&) = default;
};

/// One light's part of the equation at the point, each term as the slides
/// write it (before attenuation), and the core's breakdown.
struct ProbeLightTerms {
  LightContribution c;           ///< core shade(): l, r, h, dots, d, att, attenuated terms
  glm::vec3 kaLa{0.0f};          ///< ka·La
  glm::vec3 kdLdDiffuse{0.0f};   ///< kd·Ld·max(n·l,0)
  glm::vec3 ksLsSpecular{0.0f};  ///< ks·Ls·spec (× normalisation), spec = s^α where n·l > 0
  glm::vec3 total{0.0f};         ///< ka·La + att·(diffuse + specular)
};

struct ProbeReading {
  SurfaceAnchor anchor;
  glm::vec3 objectPosition{0.0f};  ///< in the part's object space
  glm::vec3 position{0.0f};        ///< world
  glm::vec3 normal{0.0f};          ///< world normal as the renderer computes it (chosen normal matrix), not unit
  glm::vec3 eye{0.0f};
  LightingModel model = LightingModel::Phong;
  SpecularNormalisation normalisation = SpecularNormalisation::None;
  float shininess = 0.0f;
  float specularScale = 1.0f;
  ShadingResult shading;  ///< the equation at this exact point
  std::vector<ProbeLightTerms> lights;

  /// Per-vertex (Gouraud) shading: the pixel is not the equation at the
  /// point but the interpolation of the equation at the triangle's corners.
  bool perVertex = false;
  std::array<glm::vec3, 3> vertexColours{};  ///< unclamped, at the three corners

  glm::vec3 pixelColour{0.0f};          ///< what the renderer writes here, in [0,1]
  std::array<std::uint8_t, 3> pixel{};  ///< round(255·pixelColour)
};

}  // namespace lightlab

namespace lightlab {

/// The probe's arrows at a reading for light `light`: n, l, v, r, h from the
/// point, each `length` long (world units), in the colours of the legend.
struct ProbeArrow {
  char name;  ///< 'n', 'l', 'v', 'r' or 'h'
  glm::vec3 from{0.0f};
  glm::vec3 to{0.0f};
  unsigned int colour = 0;  ///< RGBA, 0xAABBGGRR as ImGui's IM_COL32
};
std::vector<ProbeArrow> probeArrows(const ProbeReading& reading, std::size_t light, float length);
/// How long the arrows are drawn: a fixed share of the view's height at the
/// probed point, so they read the same at any zoom. `fovyDeg` of the camera.
float probeArrowLength(const ProbeReading& reading, float fovyDeg);

}  // namespace lightlab

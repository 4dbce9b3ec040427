#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/mesh.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <span>

namespace lightlab {

/// Where a ray meets a mesh, in the mesh's object space and in world space.
struct MeshHit {
  float t = 0.0f;               ///< world-space distance along the ray
  std::uint32_t triangle = 0;   ///< index of the triangle (indices[3·triangle..])
  glm::vec3 barycentric{0.0f};  ///< weights of the triangle's three vertices
  glm::vec3 objectPosition{0.0f};
  glm::vec3 objectNormal{0.0f};  ///< interpolated, not normalised
};

/// The nearest front- or back-facing triangle the ray hits, with the ray in
/// world space and the mesh placed by a model matrix whose inverse is
/// `inverseModel`. Möller–Trumbore per triangle: exact for the flat
/// built-ins, and for curved meshes it meets the same triangles the
/// rasteriser draws.
std::optional<MeshHit> intersect(const Ray& worldRay, const TriangleMesh& mesh, const glm::mat4& inverseModel);

/// The same, testing only the triangles listed in `candidateTriangles`
/// (indices into the mesh's triangle list), for callers that cull first.
std::optional<MeshHit> intersect(const Ray& worldRay, const TriangleMesh& mesh, const glm::mat4& inverseModel,
                                 std::span<const std::uint32_t> candidateTriangles);

/// The point of a mesh nearest to `objectPoint` (both in the mesh's object
/// space), as the triangle it lies on and its weights there: how the vector
/// probe finds "the same point" again after the mesh is retessellated.
struct MeshPoint {
  std::uint32_t triangle = 0;
  glm::vec3 barycentric{0.0f};
  glm::vec3 objectPosition{0.0f};
  float distance = 0.0f;
};
std::optional<MeshPoint> closestPoint(const TriangleMesh& mesh, const glm::vec3& objectPoint);

}  // namespace lightlab

#include "lightlab/raycast.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace lightlab {

std::optional<MeshHit> intersect(const Ray& worldRay, const TriangleMesh& mesh, const glm::mat4& inverseModel) {
  // In object space the ray is o' + t·d' with d' = M⁻¹·d not renormalised, so
  // t stays the world-space distance along the unit world direction.
  const glm::vec3 o(inverseModel * glm::vec4(worldRay.origin, 1.0f));
  const glm::vec3 d(inverseModel * glm::vec4(worldRay.direction, 0.0f));

  std::optional<MeshHit> best;
  const std::size_t triangles = mesh.triangleCount();
  for (std::size_t tri = 0; tri < triangles; ++tri) {
    const std::uint32_t i0 = mesh.indices[3 * tri], i1 = mesh.indices[3 * tri + 1], i2 = mesh.indices[3 * tri + 2];
    const glm::vec3& p0 = mesh.positions[i0];
    const glm::vec3 e1 = mesh.positions[i1] - p0;
    const glm::vec3 e2 = mesh.positions[i2] - p0;
    const glm::vec3 pv = glm::cross(d, e2);
    const float det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-12f) {
      continue;  // ray parallel to the triangle, or a degenerate triangle
    }
    const float invDet = 1.0f / det;
    const glm::vec3 tv = o - p0;
    const float b1 = glm::dot(tv, pv) * invDet;
    if (b1 < 0.0f || b1 > 1.0f) {
      continue;
    }
    const glm::vec3 qv = glm::cross(tv, e1);
    const float b2 = glm::dot(d, qv) * invDet;
    if (b2 < 0.0f || b1 + b2 > 1.0f) {
      continue;
    }
    const float t = glm::dot(e2, qv) * invDet;
    if (t <= 0.0f || (best && t >= best->t)) {
      continue;
    }
    MeshHit hit;
    hit.t = t;
    hit.triangle = static_cast<std::uint32_t>(tri);
    hit.barycentric = glm::vec3(1.0f - b1 - b2, b1, b2);
    hit.objectPosition = o + t * d;
    hit.objectNormal = hit.barycentric.x * mesh.normals[i0] + hit.barycentric.y * mesh.normals[i1] +
                       hit.barycentric.z * mesh.normals[i2];
    best = hit;
  }
  return best;
}

}  // namespace lightlab

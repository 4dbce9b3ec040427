#include "lightlab/raycast.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace lightlab {

namespace {

// The ray in object space: o' + t·d' with d' = M⁻¹·d not renormalised, so t
// stays the world-space distance along the unit world direction.
struct ObjectRay {
  glm::vec3 o;
  glm::vec3 d;
};

ObjectRay toObjectSpace(const Ray& worldRay, const glm::mat4& inverseModel) {
  return {glm::vec3(inverseModel * glm::vec4(worldRay.origin, 1.0f)),
          glm::vec3(inverseModel * glm::vec4(worldRay.direction, 0.0f))};
}

// Möller–Trumbore; keeps `best` when the triangle is missed or farther.
void testTriangle(const ObjectRay& ray, const TriangleMesh& mesh, std::size_t tri, std::optional<MeshHit>& best) {
  const std::uint32_t i0 = mesh.indices[3 * tri], i1 = mesh.indices[3 * tri + 1], i2 = mesh.indices[3 * tri + 2];
  const glm::vec3& p0 = mesh.positions[i0];
  const glm::vec3 e1 = mesh.positions[i1] - p0;
  const glm::vec3 e2 = mesh.positions[i2] - p0;
  const glm::vec3 pv = glm::cross(ray.d, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-12f) {
    return;  // ray parallel to the triangle, or a degenerate triangle
  }
  const float invDet = 1.0f / det;
  const glm::vec3 tv = ray.o - p0;
  const float b1 = glm::dot(tv, pv) * invDet;
  if (b1 < 0.0f || b1 > 1.0f) {
    return;
  }
  const glm::vec3 qv = glm::cross(tv, e1);
  const float b2 = glm::dot(ray.d, qv) * invDet;
  if (b2 < 0.0f || b1 + b2 > 1.0f) {
    return;
  }
  const float t = glm::dot(e2, qv) * invDet;
  if (t <= 0.0f || (best && t >= best->t)) {
    return;
  }
  MeshHit hit;
  hit.t = t;
  hit.triangle = static_cast<std::uint32_t>(tri);
  hit.barycentric = glm::vec3(1.0f - b1 - b2, b1, b2);
  hit.objectPosition = ray.o + t * ray.d;
  hit.objectNormal = hit.barycentric.x * mesh.normals[i0] + hit.barycentric.y * mesh.normals[i1] +
                     hit.barycentric.z * mesh.normals[i2];
  best = hit;
}

}  // namespace

std::optional<MeshHit> intersect(const Ray& worldRay, const TriangleMesh& mesh, const glm::mat4& inverseModel) {
  const ObjectRay ray = toObjectSpace(worldRay, inverseModel);
  std::optional<MeshHit> best;
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    testTriangle(ray, mesh, tri, best);
  }
  return best;
}

std::optional<MeshHit> intersect(const Ray& worldRay, const TriangleMesh& mesh, const glm::mat4& inverseModel,
                                 std::span<const std::uint32_t> candidateTriangles) {
  const ObjectRay ray = toObjectSpace(worldRay, inverseModel);
  std::optional<MeshHit> best;
  for (std::uint32_t tri : candidateTriangles) {
    if (tri < mesh.triangleCount()) {
      testTriangle(ray, mesh, tri, best);
    }
  }
  return best;
}

}  // namespace lightlab

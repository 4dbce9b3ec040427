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

// The weights of the point of triangle (a, b, c) nearest to p: the region of
// the triangle's plane p projects into (a vertex, an edge or the inside)
// decides which feature is nearest.
glm::vec3 nearestWeights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) {
    return {1, 0, 0};
  }
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) {
    return {0, 1, 0};
  }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float v = d1 / (d1 - d3);  // on edge ab
    return {1.0f - v, v, 0};
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) {
    return {0, 0, 1};
  }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float w = d2 / (d2 - d6);  // on edge ac
    return {1.0f - w, 0, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));  // on edge bc
    return {0, 1.0f - w, w};
  }
  const float sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0f)) {
    return {1, 0, 0};  // a degenerate triangle: its first corner
  }
  const float v = vb / sum, w = vc / sum;
  return {1.0f - v - w, v, w};
}

}  // namespace

std::optional<MeshPoint> closestPoint(const TriangleMesh& mesh, const glm::vec3& objectPoint) {
  std::optional<MeshPoint> best;
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * tri]];
    const glm::vec3& b = mesh.positions[mesh.indices[3 * tri + 1]];
    const glm::vec3& c = mesh.positions[mesh.indices[3 * tri + 2]];
    const glm::vec3 weights = nearestWeights(objectPoint, a, b, c);
    const glm::vec3 q = weights.x * a + weights.y * b + weights.z * c;
    const float distance = glm::length(q - objectPoint);
    if (!best || distance < best->distance) {
      best = MeshPoint{static_cast<std::uint32_t>(tri), weights, q, distance};
    }
  }
  return best;
}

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

#include "lightlab/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab {

Aabb TriangleMesh::bounds() const {
  Aabb box;
  for (const glm::vec3& p : positions) {
    box.include(p);
  }
  return box;
}

namespace {

void addQuad(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

// A (u, v) grid of (uCount+1)·(vCount+1) vertices, where ∂p/∂u × ∂p/∂v points
// outwards; the quads are then wound counter-clockwise seen from outside.
// Triangles that collapse at a pole (two equal corners) are left out.
template <typename Surface>
TriangleMesh makeGrid(int uCount, int vCount, Surface surface) {
  TriangleMesh mesh;
  for (int i = 0; i <= uCount; ++i) {
    for (int j = 0; j <= vCount; ++j) {
      glm::vec3 p, n;
      surface(static_cast<float>(i) / static_cast<float>(uCount), static_cast<float>(j) / static_cast<float>(vCount), p,
              n);
      mesh.positions.push_back(p);
      mesh.normals.push_back(n);
    }
  }
  const auto at = [vCount](int i, int j) { return static_cast<std::uint32_t>(i * (vCount + 1) + j); };
  for (int i = 0; i < uCount; ++i) {
    for (int j = 0; j < vCount; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (mesh.positions[b] != mesh.positions[c]) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
      }
      if (mesh.positions[a] != mesh.positions[d]) {
        mesh.indices.insert(mesh.indices.end(), {a, c, d});
      }
    }
  }
  return mesh;
}

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

TriangleMesh makeCube() {
  TriangleMesh mesh;
  // Each face: normal n and tangents s, t with s × t = n; corners n ± s ± t.
  struct Face {
    glm::vec3 n, s, t;
  };
  const Face faces[] = {
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // up
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // down
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
  };
  for (const Face& f : faces) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const glm::vec3 corners[] = {f.n + f.s + f.t, f.n - f.s + f.t, f.n - f.s - f.t, f.n + f.s - f.t};
    for (const glm::vec3& c : corners) {
      mesh.positions.push_back(c);
      mesh.normals.push_back(f.n);
    }
    addQuad(mesh, base, base + 1, base + 2, base + 3);
  }
  return mesh;
}

TriangleMesh makeSphere(Tessellation tess) {
  const int rings = std::max(tess.rings, 2);
  const int segments = std::max(tess.segments, 3);
  return makeGrid(rings, segments, [](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float theta = u * kPi;       // from the north pole (+y) down
    const float phi = v * 2.0f * kPi;  // around +y
    // Exact poles and seam, so the grid's collapsed triangles are detected.
    const float sinTheta = (u == 0.0f || u == 1.0f) ? 0.0f : std::sin(theta);
    const float cosTheta = u == 0.0f ? 1.0f : (u == 1.0f ? -1.0f : std::cos(theta));
    p = glm::vec3(sinTheta * std::cos(phi), cosTheta, -sinTheta * std::sin(phi));
    if (sinTheta == 0.0f) {
      p.x = 0.0f;
      p.z = 0.0f;
    }
    n = p;
  });
}

TriangleMesh makeTorus(Tessellation tess) {
  const int segments = std::max(tess.segments, 3);
  const int rings = std::max(tess.rings, 3);
  return makeGrid(segments, rings, [](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float around = u * 2.0f * kPi;
    const float tube = v * 2.0f * kPi;
    const glm::vec3 radial(std::cos(around), 0.0f, -std::sin(around));
    n = std::cos(tube) * radial + glm::vec3(0.0f, std::sin(tube), 0.0f);
    p = kTorusMajorRadius * radial + kTorusMinorRadius * n;
  });
}

TriangleMesh makePlane() {
  TriangleMesh mesh;
  mesh.positions = {{-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}};
  mesh.normals.assign(4, glm::vec3(0, 1, 0));
  addQuad(mesh, 0, 1, 2, 3);
  return mesh;
}

TriangleMesh makeBuiltinMesh(BuiltinMesh kind, Tessellation tess) {
  switch (kind) {
    case BuiltinMesh::Cube: return makeCube();
    case BuiltinMesh::Sphere: return makeSphere(tess);
    case BuiltinMesh::Torus: return makeTorus(tess);
    case BuiltinMesh::Plane: return makePlane();
  }
  return makeCube();
}

const char* builtinMeshName(BuiltinMesh kind) {
  switch (kind) {
    case BuiltinMesh::Cube: return "cube";
    case BuiltinMesh::Sphere: return "sphere";
    case BuiltinMesh::Torus: return "torus";
    case BuiltinMesh::Plane: return "plane";
  }
  return "cube";
}

}  // namespace lightlab

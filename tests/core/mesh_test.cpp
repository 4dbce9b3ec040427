#include "lightlab/mesh.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace lightlab {
namespace {

using test::vecNear;

constexpr BuiltinMesh kAllBuiltins[] = {BuiltinMesh::Cube, BuiltinMesh::Sphere, BuiltinMesh::Torus, BuiltinMesh::Plane};

TEST(Cube, HasTwentyFourVerticesTwelveTrianglesAndUnitBounds) {
  const TriangleMesh cube = makeCube();
  EXPECT_EQ(cube.positions.size(), 24u);
  EXPECT_EQ(cube.normals.size(), 24u);
  EXPECT_EQ(cube.indices.size(), 36u);
  EXPECT_EQ(cube.triangleCount(), 12u);
  const Aabb b = cube.bounds();
  EXPECT_TRUE(vecNear(b.min, glm::vec3(-1), 0.0f));
  EXPECT_TRUE(vecNear(b.max, glm::vec3(1), 0.0f));
}

// Flat face normals: each vertex's normal is one of ±x, ±y, ±z, and the
// vertex lies on that face (its coordinate along the normal is 1); four
// vertices per face.
TEST(Cube, HasFlatFaceNormals) {
  const TriangleMesh cube = makeCube();
  int perFace[6] = {};
  for (std::size_t i = 0; i < cube.positions.size(); ++i) {
    const glm::vec3 n = cube.normals[i];
    EXPECT_FLOAT_EQ(glm::dot(n, n), 1.0f);
    EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "not axis-aligned";
    EXPECT_FLOAT_EQ(glm::dot(cube.positions[i], n), 1.0f) << "vertex not on its face";
    const int axis = n.x != 0 ? 0 : (n.y != 0 ? 1 : 2);
    ++perFace[2 * axis + (n[axis] > 0 ? 0 : 1)];
  }
  for (const int count : perFace) {
    EXPECT_EQ(count, 4);
  }
}

TEST(BuiltinMesh, IndicesAndNormalsAreConsistent) {
  for (const BuiltinMesh kind : kAllBuiltins) {
    SCOPED_TRACE(builtinMeshName(kind));
    const TriangleMesh mesh = makeBuiltinMesh(kind);
    EXPECT_EQ(mesh.positions.size(), mesh.normals.size());
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    EXPECT_GT(mesh.triangleCount(), 0u);
    for (const std::uint32_t i : mesh.indices) {
      ASSERT_LT(i, mesh.positions.size());
    }
  }
}

// Counter-clockwise from outside: the geometric normal (p1 − p0) × (p2 − p0)
// points the same way as every one of the triangle's vertex normals, and no
// triangle has zero area (relative to its edge lengths).
TEST(BuiltinMesh, EveryTriangleIsCounterClockwiseFromOutsideAndHasArea) {
  for (const BuiltinMesh kind : kAllBuiltins) {
    SCOPED_TRACE(builtinMeshName(kind));
    const TriangleMesh mesh = makeBuiltinMesh(kind);
    int wrong = 0, flat = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
      const std::uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
      const glm::vec3 e1 = mesh.positions[i1] - mesh.positions[i0];
      const glm::vec3 e2 = mesh.positions[i2] - mesh.positions[i0];
      const glm::vec3 g = glm::cross(e1, e2);
      if (!(glm::length(g) > 1e-6f * glm::length(e1) * glm::length(e2))) {
        ++flat;
        ADD_FAILURE() << "zero-area triangle " << t;
        continue;
      }
      for (const std::uint32_t i : {i0, i1, i2}) {
        if (!(glm::dot(g, mesh.normals[i]) > 0.0f)) {
          ++wrong;
          ADD_FAILURE() << "triangle " << t << " is wound against vertex " << i << "'s normal";
        }
      }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(flat, 0);
  }
}

// For the convex built-ins "outside" is also "away from the centre".
TEST(BuiltinMesh, ConvexMeshesFaceAwayFromTheirCentre) {
  for (const BuiltinMesh kind : {BuiltinMesh::Cube, BuiltinMesh::Sphere}) {
    SCOPED_TRACE(builtinMeshName(kind));
    const TriangleMesh mesh = makeBuiltinMesh(kind);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
      const glm::vec3& p0 = mesh.positions[mesh.indices[3 * t]];
      const glm::vec3& p1 = mesh.positions[mesh.indices[3 * t + 1]];
      const glm::vec3& p2 = mesh.positions[mesh.indices[3 * t + 2]];
      EXPECT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), (p0 + p1 + p2) / 3.0f), 0.0f) << "triangle " << t;
    }
  }
}

TEST(Sphere, NormalsAreUnitAndEqualPositions) {
  const TriangleMesh sphere = makeSphere();
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(sphere.normals[i]), 1.0f, 1e-6f);
    EXPECT_TRUE(vecNear(sphere.normals[i], sphere.positions[i], 1e-6f)) << "vertex " << i;
  }
  const Aabb b = sphere.bounds();
  EXPECT_TRUE(vecNear(b.min, glm::vec3(-1), 1e-5f));
  EXPECT_TRUE(vecNear(b.max, glm::vec3(1), 1e-5f));
}

// The contract asks for at least 64 segments around and 32 from pole to pole:
// at least 64 distinct longitudes on the equator ring and 32 bands, i.e.
// 2·64 triangles at the two pole caps and 2·64 per band between.
TEST(Sphere, DefaultTessellationMeetsContract) {
  const Tessellation defaults;
  EXPECT_GE(defaults.segments, 64);
  EXPECT_GE(defaults.rings, 32);
  const TriangleMesh sphere = makeSphere();
  EXPECT_GE(sphere.triangleCount(), static_cast<std::size_t>(2 * 64 * (32 - 1)));
}

TEST(Torus, NormalsPointAwayFromTheTubeCentre) {
  const TriangleMesh torus = makeTorus();
  for (std::size_t i = 0; i < torus.positions.size(); ++i) {
    const glm::vec3 p = torus.positions[i];
    const glm::vec3 ringCentre = kTorusMajorRadius * glm::normalize(glm::vec3(p.x, 0, p.z));
    EXPECT_NEAR(glm::length(p - ringCentre), kTorusMinorRadius, 1e-5f);
    EXPECT_TRUE(vecNear(torus.normals[i], glm::normalize(p - ringCentre), 1e-5f)) << "vertex " << i;
  }
}

TEST(Plane, IsUnitSquareInXzWithNormalUp) {
  const TriangleMesh plane = makePlane();
  EXPECT_EQ(plane.triangleCount(), 2u);
  for (const glm::vec3& n : plane.normals) {
    EXPECT_TRUE(vecNear(n, {0, 1, 0}, 0.0f));
  }
  const Aabb b = plane.bounds();
  EXPECT_TRUE(vecNear(b.min, {-1, 0, -1}, 0.0f));
  EXPECT_TRUE(vecNear(b.max, {1, 0, 1}, 0.0f));
}

TEST(BuiltinMesh, NamesMatchTheContract) {
  EXPECT_STREQ(builtinMeshName(BuiltinMesh::Cube), "cube");
  EXPECT_STREQ(builtinMeshName(BuiltinMesh::Sphere), "sphere");
  EXPECT_STREQ(builtinMeshName(BuiltinMesh::Torus), "torus");
  EXPECT_STREQ(builtinMeshName(BuiltinMesh::Plane), "plane");
}

}  // namespace
}  // namespace lightlab

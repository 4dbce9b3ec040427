// The simplified copy drawn while the view moves (issue 13): within its
// triangle budget, the same shape (bounds, volume), normals that are unit
// length and point the way the surface faces, and no copy for small meshes.
#include "assets/mesh_simplification.hpp"
#include "assets/normal_generation.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace lightlab::assets {
namespace {

// 600 × 300 × 2 = 360 000 triangles, above kSimplifyAboveTriangles.
TriangleMesh largeSphere() {
  return makeSphere({600, 300});
}

// The volume the triangles enclose (divergence theorem); positive when they
// wind counter-clockwise seen from outside, as TriangleMesh promises.
double enclosedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const glm::dvec3 a = m.positions[m.indices[i]];
    const glm::dvec3 b = m.positions[m.indices[i + 1]];
    const glm::dvec3 c = m.positions[m.indices[i + 2]];
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

TEST(MeshSimplification, CopyStaysWithinTheTriangleBudget) {
  const TriangleMesh sphere = largeSphere();
  ASSERT_GT(sphere.triangleCount(), kSimplifyAboveTriangles);
  const auto copy = simplifiedCopy(sphere);
  ASSERT_TRUE(copy);
  EXPECT_LE(copy->triangleCount(), kSimplifiedTriangles);
  // Not simplified away to nothing: most of the budget is used.
  EXPECT_GT(copy->triangleCount(), kSimplifiedTriangles / 2);
  EXPECT_EQ(copy->positions.size(), copy->normals.size());
  for (std::uint32_t index : copy->indices) {
    ASSERT_LT(index, copy->positions.size());
  }
}

TEST(MeshSimplification, ABudgetOfTheCallersIsKeptToo) {
  SimplifyOptions options;
  options.targetTriangles = 5'000;
  const auto copy = simplifiedCopy(largeSphere(), options);
  ASSERT_TRUE(copy);
  EXPECT_LE(copy->triangleCount(), 5'000u);
  EXPECT_GT(copy->triangleCount(), 2'500u);
}

TEST(MeshSimplification, KeepsTheBoundsAndTheVolume) {
  const TriangleMesh sphere = largeSphere();
  const auto copy = simplifiedCopy(sphere);
  ASSERT_TRUE(copy);
  const Aabb full = sphere.bounds();
  const Aabb simple = copy->bounds();
  for (int axis = 0; axis < 3; ++axis) {
    // Within the original's box, and filling it to within 1%.
    EXPECT_GE(simple.min[axis], full.min[axis] - 1e-6f);
    EXPECT_LE(simple.max[axis], full.max[axis] + 1e-6f);
    EXPECT_NEAR(simple.max[axis] - simple.min[axis], full.max[axis] - full.min[axis],
                0.01f * (full.max[axis] - full.min[axis]));
  }
  // The silhouette's proxy: the enclosed volume within 1% (a collapse that
  // folded triangles over or lost a cap would change it).
  EXPECT_NEAR(enclosedVolume(*copy), enclosedVolume(sphere), 0.01 * enclosedVolume(sphere));
}

TEST(MeshSimplification, NormalsAreUnitLengthAndFaceOutward) {
  const auto copy = simplifiedCopy(largeSphere());
  ASSERT_TRUE(copy);
  for (std::size_t i = 0; i < copy->normals.size(); ++i) {
    const glm::vec3 n = copy->normals[i];
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << "vertex " << i;
    // On a unit sphere the outward normal is the position itself.
    ASSERT_GT(glm::dot(n, glm::normalize(copy->positions[i])), 0.99f) << "vertex " << i;
  }
}

TEST(MeshSimplification, AFlatShadedModelStaysFlat) {
  // Flat normals split every vertex: the copy reaches its budget all the same,
  // and its normals are flat again (Model ▸ Normals: Flat), not smoothed.
  TriangleMesh faceted = largeSphere();
  generateNormals(faceted, NormalGeneration::Flat, 0.0f);
  ASSERT_GT(faceted.positions.size(), 2 * largeSphere().positions.size());
  SimplifyOptions options;
  options.normals = NormalGeneration::Flat;
  const auto copy = simplifiedCopy(faceted, options);
  ASSERT_TRUE(copy);
  EXPECT_LE(copy->triangleCount(), kSimplifiedTriangles);
  EXPECT_NEAR(enclosedVolume(*copy), enclosedVolume(faceted), 0.01 * enclosedVolume(faceted));
  for (std::size_t t = 0; t < copy->triangleCount(); ++t) {
    const glm::vec3 a = copy->normals[copy->indices[3 * t]];
    ASSERT_EQ(a, copy->normals[copy->indices[3 * t + 1]]) << "triangle " << t;
    ASSERT_EQ(a, copy->normals[copy->indices[3 * t + 2]]) << "triangle " << t;
  }
}

TEST(MeshSimplification, AMeshUnderTheThresholdGetsNoCopy) {
  const TriangleMesh projectorSphere = makeSphere({256, 128});  // the tessellation slider's finest
  EXPECT_FALSE(wantsSimplifiedCopy(projectorSphere));
  EXPECT_FALSE(simplifiedCopy(projectorSphere));
  EXPECT_FALSE(simplifiedCopy(makeCube()));
  EXPECT_TRUE(wantsSimplifiedCopy(largeSphere()));
}

}  // namespace
}  // namespace lightlab::assets

#include "lightlab/raycast.hpp"

#include "lightlab/transform.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace lightlab {
namespace {

using test::vecNear;

// Straight down −z onto the untransformed cube: it meets the front face
// z = 1 at (0.25, −0.5, 1) after 5 − 1 = 4 units, normal (0,0,1).
TEST(Raycast, HitsCubeFrontFace) {
  const TriangleMesh cube = makeCube();
  const auto hit = intersect(Ray{{0.25f, -0.5f, 5}, {0, 0, -1}}, cube, glm::mat4(1.0f));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 4.0f, 1e-5f);
  EXPECT_TRUE(vecNear(hit->objectPosition, {0.25f, -0.5f, 1}, 1e-5f));
  EXPECT_TRUE(vecNear(hit->objectNormal, {0, 0, 1}, 1e-5f));
  EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0f, 1e-5f);
  // The barycentric weights reproduce the hit point from the triangle.
  const std::uint32_t* idx = &cube.indices[3 * static_cast<std::size_t>(hit->triangle)];
  const glm::vec3 p = hit->barycentric.x * cube.positions[idx[0]] + hit->barycentric.y * cube.positions[idx[1]] +
                      hit->barycentric.z * cube.positions[idx[2]];
  EXPECT_TRUE(vecNear(p, hit->objectPosition, 1e-5f));
}

TEST(Raycast, NearestOfFrontAndBackFace) {
  const TriangleMesh cube = makeCube();
  // From inside the cube the ray meets the back-facing side it looks at.
  const auto inside = intersect(Ray{{0, 0, 0}, {1, 0, 0}}, cube, glm::mat4(1.0f));
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->t, 1.0f, 1e-5f);
  EXPECT_TRUE(vecNear(inside->objectNormal, {1, 0, 0}, 1e-5f));
}

TEST(Raycast, MissesWhenRayPassesBesideOrPointsAway) {
  const TriangleMesh cube = makeCube();
  EXPECT_FALSE(intersect(Ray{{2, 0, 5}, {0, 0, -1}}, cube, glm::mat4(1.0f)).has_value());
  EXPECT_FALSE(intersect(Ray{{0, 0, 5}, {0, 0, 1}}, cube, glm::mat4(1.0f)).has_value());
}

// M = T(1,2,3)·S(2,0.5,4): the cube spans x ∈ [−1,3], y ∈ [1.5,2.5], z ∈ [−1,7].
// A ray along −x from (10, 2.2, 3.4) meets x = 3 after t = 7 at (3, 2.2, 3.4),
// which is object point ((3−1)/2, (2.2−2)/0.5, (3.4−3)/4) = (1, 0.4, 0.1).
TEST(Raycast, HitsNonUniformlyScaledCube) {
  const TriangleMesh cube = makeCube();
  const glm::mat4 m = composeModelMatrix({Translate{{1, 2, 3}}, Scale{{2, 0.5f, 4}}});
  const auto inv = inverseOf(m);
  ASSERT_TRUE(inv.has_value());
  const auto hit = intersect(Ray{{10, 2.2f, 3.4f}, {-1, 0, 0}}, cube, *inv);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 7.0f, 1e-5f);
  EXPECT_TRUE(vecNear(hit->objectPosition, {1, 0.4f, 0.1f}, 1e-5f));
  EXPECT_TRUE(vecNear(hit->objectNormal, {1, 0, 0}, 1e-5f));
  const auto n = normalMatrixOf(m);
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(vecNear(glm::normalize(n->apply(hit->objectNormal)), {1, 0, 0}, 1e-6f));

  // Down onto the top face y = 2.5: from (0, 10, 5), t = 7.5.
  const auto top = intersect(Ray{{0, 10, 5}, {0, -1, 0}}, cube, *inv);
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->t, 7.5f, 1e-5f);
  EXPECT_TRUE(vecNear(top->objectPosition, {-0.5f, 1, 0.5f}, 1e-5f));
  EXPECT_TRUE(vecNear(top->objectNormal, {0, 1, 0}, 1e-5f));
}

// Under a scale after a rotation (a shear of the cube into a parallelepiped)
// the hit point and normal are still right: rays aimed from outside at random
// points of random faces, from random directions on the outer side, come back
// with that point, that face's normal, and t equal to the distance travelled.
TEST(Raycast, HitsShearedCubeAtExpectedPointAndNormal) {
  const TriangleMesh cube = makeCube();
  const glm::mat4 m = composeModelMatrix({Translate{{0.5f, -1, 2}}, Scale{{3, 1, 0.5f}}, Rotate{30, {0, 0, 1}}});
  const auto inv = inverseOf(m);
  const auto nm = normalMatrixOf(m);
  ASSERT_TRUE(inv.has_value() && nm.has_value());

  std::mt19937 rng(3u);
  std::uniform_real_distribution<float> onFace(-0.9f, 0.9f), spread(-0.6f, 0.6f), dist(1.0f, 10.0f);
  const glm::vec3 faceNormals[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int trial = 0; trial < 300; ++trial) {
    const glm::vec3 face = faceNormals[trial % 6];
    // A point on the face: the normal's axis at ±1, the other two free.
    glm::vec3 q = face;
    for (int a = 0; a < 3; ++a) {
      if (face[a] == 0.0f) {
        q[a] = onFace(rng);
      }
    }
    const glm::vec3 world(m * glm::vec4(q, 1));
    const glm::vec3 worldNormal = glm::normalize(nm->apply(face));
    // Any start on the outer side of the face's plane sees this face first,
    // as the body is convex.
    const glm::vec3 offDir = glm::normalize(worldNormal + glm::vec3(spread(rng), spread(rng), spread(rng)));
    if (glm::dot(offDir, worldNormal) < 0.2f) {
      continue;
    }
    const float d = dist(rng);
    const Ray ray{world + d * offDir, -offDir};
    const auto hit = intersect(ray, cube, *inv);
    ASSERT_TRUE(hit.has_value()) << "trial " << trial;
    EXPECT_NEAR(hit->t, d, 1e-4f * d) << "trial " << trial;
    EXPECT_TRUE(vecNear(hit->objectPosition, q, 1e-4f)) << "trial " << trial;
    EXPECT_TRUE(vecNear(hit->objectNormal, face, 1e-5f)) << "trial " << trial;
    EXPECT_TRUE(vecNear(glm::normalize(nm->apply(hit->objectNormal)), worldNormal, 1e-5f)) << "trial " << trial;
  }
}

// Nearest points of the cube: straight off a face, beyond an edge and
// beyond a corner each find the feature the geometry says.
TEST(ClosestPoint, FaceEdgeAndCornerOfTheCube) {
  const TriangleMesh cube = makeCube();
  const auto face = closestPoint(cube, {0.3f, -0.2f, 3.0f});
  ASSERT_TRUE(face.has_value());
  EXPECT_TRUE(vecNear(face->objectPosition, {0.3f, -0.2f, 1.0f}, 1e-5f));
  EXPECT_NEAR(face->distance, 2.0f, 1e-5f);
  const auto edge = closestPoint(cube, {2.0f, 2.0f, 0.25f});
  ASSERT_TRUE(edge.has_value());
  EXPECT_TRUE(vecNear(edge->objectPosition, {1.0f, 1.0f, 0.25f}, 1e-5f));
  const auto corner = closestPoint(cube, {2.0f, -3.0f, 4.0f});
  ASSERT_TRUE(corner.has_value());
  EXPECT_TRUE(vecNear(corner->objectPosition, {1.0f, -1.0f, 1.0f}, 1e-5f));
  EXPECT_NEAR(corner->distance, std::sqrt(1.0f + 4.0f + 9.0f), 1e-5f);
  // The weights reproduce the point from its triangle.
  const std::uint32_t* idx = &cube.indices[3 * static_cast<std::size_t>(face->triangle)];
  const glm::vec3 p = face->barycentric.x * cube.positions[idx[0]] + face->barycentric.y * cube.positions[idx[1]] +
                      face->barycentric.z * cube.positions[idx[2]];
  EXPECT_TRUE(vecNear(p, face->objectPosition, 1e-5f));
  EXPECT_FALSE(closestPoint(TriangleMesh{}, {0, 0, 0}).has_value());
}

// Against brute force: no sample of any triangle is nearer than the answer,
// for points inside, outside and near a coarse sphere (every region of the
// nearest-feature test is met).
TEST(ClosestPoint, NoSampledSurfacePointIsNearer) {
  const TriangleMesh sphere = makeSphere({6, 4});
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-1.6f, 1.6f);
  constexpr int kSteps = 12;
  for (int trial = 0; trial < 40; ++trial) {
    const glm::vec3 p(coord(rng), coord(rng), coord(rng));
    const auto nearest = closestPoint(sphere, p);
    ASSERT_TRUE(nearest.has_value());
    EXPECT_NEAR(glm::length(nearest->objectPosition - p), nearest->distance, 1e-5f);
    float sampled = 1e9f;
    for (std::size_t tri = 0; tri < sphere.triangleCount(); ++tri) {
      const glm::vec3& a = sphere.positions[sphere.indices[3 * tri]];
      const glm::vec3& b = sphere.positions[sphere.indices[3 * tri + 1]];
      const glm::vec3& c = sphere.positions[sphere.indices[3 * tri + 2]];
      for (int i = 0; i <= kSteps; ++i) {
        for (int j = 0; i + j <= kSteps; ++j) {
          const float u = static_cast<float>(i) / kSteps, v = static_cast<float>(j) / kSteps;
          sampled = std::min(sampled, glm::length((1.0f - u - v) * a + u * b + v * c - p));
        }
      }
    }
    EXPECT_LE(nearest->distance, sampled + 1e-5f) << "trial " << trial;
  }
}

// The probe's use: a point of a coarse sphere is found again on a finer one
// within the difference of the two tessellations.
TEST(ClosestPoint, FindsTheSamePointAfterRetessellation) {
  const TriangleMesh coarse = makeSphere({8, 4});
  const TriangleMesh fine = makeSphere({64, 32});
  const std::uint32_t* idx = &coarse.indices[std::size_t{3} * 5];
  const glm::vec3 onCoarse = (coarse.positions[idx[0]] + coarse.positions[idx[1]] + coarse.positions[idx[2]]) / 3.0f;
  const auto again = closestPoint(fine, onCoarse);
  ASSERT_TRUE(again.has_value());
  EXPECT_LT(again->distance, 0.2f);
  EXPECT_GT(glm::dot(glm::normalize(again->objectPosition), glm::normalize(onCoarse)), 0.99f);
}

}  // namespace
}  // namespace lightlab

#include "lightlab/raycast.hpp"

#include "lightlab/transform.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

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

}  // namespace
}  // namespace lightlab

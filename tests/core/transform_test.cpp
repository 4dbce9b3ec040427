#include "lightlab/transform.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <functional>
#include <random>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::transform_tests {
namespace {

using test::matNear;
using test::rows3;
using test::rows4;
using test::vecNear;

constexpr float kTol = 1e-6f;

// --- The slides' examples, element by element ------------------------------

// setTranslate(0,1,0); rotate(90,0,0,1) gives M = T·R with
//   R = Rz(90°) = [cos −sin 0; sin cos 0; 0 0 1] = [0 −1 0; 1 0 0; 0 0 1]
//   T = translation by (0,1,0)
// so M = [0 −1 0 0; 1 0 0 1; 0 0 1 0; 0 0 0 1]. The vertex (1,0,0) is first
// rotated to (0,1,0), then moved to (0,2,0).
TEST(ModelMatrix, SlidesTranslateThenRotateIsTR) {
  const glm::mat4 m = composeModelMatrix({Translate{{0, 1, 0}}, Rotate{90, {0, 0, 1}}});
  EXPECT_TRUE(matNear(m,
                      rows4({0, -1, 0, 0,  //
                             1, 0, 0, 1,   //
                             0, 0, 1, 0,   //
                             0, 0, 0, 1}),
                      kTol));
  EXPECT_TRUE(vecNear(glm::vec3(m * glm::vec4(1, 0, 0, 1)), {0, 2, 0}, kTol));
}

// The normal matrix of T·R: the translation has no effect on directions and
// R is orthonormal, so N = (R⁻¹)ᵀ = R = [0 −1 0; 1 0 0; 0 0 1].
TEST(NormalMatrix, SlidesTranslateThenRotate) {
  const auto n = normalMatrixOf(composeModelMatrix({Translate{{0, 1, 0}}, Rotate{90, {0, 0, 1}}}));
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(matNear(n->m,
                      rows3({0, -1, 0,  //
                             1, 0, 0,   //
                             0, 0, 1}),
                      kTol));
  // The cube's front normal (0,0,1) is unchanged by a rotation about z; its
  // right normal (1,0,0) turns to (0,1,0).
  EXPECT_TRUE(vecNear(n->apply({0, 0, 1}), {0, 0, 1}, kTol));
  EXPECT_TRUE(vecNear(n->apply({1, 0, 0}), {0, 1, 0}, kTol));
}

// setRotate(90,0,1,0): Ry(90°) = [cos 0 sin; 0 1 0; −sin 0 cos] = [0 0 1; 0 1 0; −1 0 0].
// Counter-clockwise seen from +y: x goes to −z, z goes to x.
TEST(ModelMatrix, SlidesRotateAboutY) {
  const glm::mat4 m = composeModelMatrix({Rotate{90, {0, 1, 0}}});
  EXPECT_TRUE(matNear(m,
                      rows4({0, 0, 1, 0,   //
                             0, 1, 0, 0,   //
                             -1, 0, 0, 0,  //
                             0, 0, 0, 1}),
                      kTol));
  EXPECT_TRUE(vecNear(glm::vec3(m * glm::vec4(1, 0, 0, 0)), {0, 0, -1}, kTol));
}

TEST(NormalMatrix, SlidesRotateAboutY) {
  const auto n = normalMatrixOf(composeModelMatrix({Rotate{90, {0, 1, 0}}}));
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(matNear(n->m,
                      rows3({0, 0, 1,  //
                             0, 1, 0,  //
                             -1, 0, 0}),
                      kTol));
}

// The other order, rotate then translate, is R·T: the translation is rotated
// too, Rz(90°)·(0,1,0) = (−1,0,0), so M = [0 −1 0 −1; 1 0 0 0; 0 0 1 0; 0 0 0 1].
TEST(ModelMatrix, LastListedOperationActsFirst) {
  const glm::mat4 m = composeModelMatrix({Rotate{90, {0, 0, 1}}, Translate{{0, 1, 0}}});
  EXPECT_TRUE(matNear(m,
                      rows4({0, -1, 0, -1,  //
                             1, 0, 0, 0,    //
                             0, 0, 1, 0,    //
                             0, 0, 0, 1}),
                      kTol));
}

// T(1,2,3)·S(2,4,0.5) = [2 0 0 1; 0 4 0 2; 0 0 0.5 3; 0 0 0 1]; its normal
// matrix is the inverse transpose of diag(2,4,0.5), i.e. diag(0.5,0.25,2).
TEST(NormalMatrix, NonUniformScaleIsReciprocalScale) {
  const glm::mat4 m = composeModelMatrix({Translate{{1, 2, 3}}, Scale{{2, 4, 0.5f}}});
  EXPECT_TRUE(matNear(m,
                      rows4({2, 0, 0, 1,     //
                             0, 4, 0, 2,     //
                             0, 0, 0.5f, 3,  //
                             0, 0, 0, 1}),
                      kTol));
  const auto n = normalMatrixOf(m);
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(matNear(n->m,
                      rows3({0.5f, 0, 0,   //
                             0, 0.25f, 0,  //
                             0, 0, 2}),
                      kTol));
}

TEST(ModelMatrix, RotationAxisLengthDoesNotMatter) {
  EXPECT_TRUE(matNear(matrixOf(Rotate{37, {0, 0, 5}}), matrixOf(Rotate{37, {0, 0, 1}}), kTol));
  EXPECT_TRUE(
      matNear(matrixOf(Rotate{-20, {1, 2, 3}}), matrixOf(Rotate{-20, glm::normalize(glm::vec3(1, 2, 3))}), kTol));
}

TEST(ModelMatrix, ZeroRotationAxisGivesIdentityNotNaN) {
  EXPECT_TRUE(matNear(matrixOf(Rotate{45, {0, 0, 0}}), glm::mat4(1.0f), 0.0f));
}

TEST(ModelMatrix, EmptyStackIsIdentity) {
  EXPECT_TRUE(matNear(composeModelMatrix({}), glm::mat4(1.0f), 0.0f));
}

// --- Perpendicularity -------------------------------------------------------

// A hand-sized example of why the inverse transpose is needed. Scale y by 2:
// the 45° plane with normal n = (1,1,0)/√2 has tangent t = (1,−1,0)/√2.
//   M·t ∝ (1,−2,0)
//   M·n ∝ (1, 2,0):   (1,2,0)·(1,−2,0) = 1 − 4 = −3   (not perpendicular)
//   N·n ∝ (1,½,0):    (1,½,0)·(1,−2,0) = 1 − 1 =  0   (perpendicular)
TEST(NormalMatrix, FixesTheSlidesStretchedPlane) {
  const glm::mat4 m = composeModelMatrix({Scale{{1, 2, 1}}});
  const auto n = normalMatrixOf(m);
  ASSERT_TRUE(n.has_value());
  const glm::vec3 normal(1, 1, 0), tangent(1, -1, 0);
  const glm::vec3 mt(m * glm::vec4(tangent, 0));
  EXPECT_TRUE(vecNear(mt, {1, -2, 0}, kTol));
  EXPECT_NEAR(glm::dot(glm::vec3(m * glm::vec4(normal, 0)), mt), -3.0f, kTol);
  EXPECT_TRUE(vecNear(n->apply(normal), {1, 0.5f, 0}, kTol));
  EXPECT_NEAR(glm::dot(n->apply(normal), mt), 0.0f, kTol);
}

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  glm::vec3 v;
  do {
    v = {g(rng), g(rng), g(rng)};
  } while (glm::dot(v, v) < 1e-4f);
  return glm::normalize(v);
}

struct RandomModel {
  bool mirrored = false;  ///< allow negative scale factors

  glm::mat4 operator()(std::mt19937& rng) const {
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    std::uniform_real_distribution<float> logScale(std::log(0.1f), std::log(10.0f));
    std::uniform_real_distribution<float> offset(-10.0f, 10.0f);
    std::bernoulli_distribution negative(0.5);
    glm::vec3 s;
    for (int i = 0; i < 3; ++i) {
      s[i] = std::exp(logScale(rng)) * (mirrored && negative(rng) ? -1.0f : 1.0f);
    }
    // A rotation on each side of the scale, so the stretch is along arbitrary
    // axes (a shear in the model's frame), plus a translation.
    return composeModelMatrix({Translate{{offset(rng), offset(rng), offset(rng)}}, Rotate{angle(rng), randomUnit(rng)},
                               Scale{s}, Rotate{angle(rng), randomUnit(rng)}});
  }
};

using NormalMapper = std::function<glm::vec3(const glm::mat4& model, const glm::vec3& normal)>;

// The largest |cos| of the angle between a transformed normal and a
// transformed tangent of the same surface, over many random models, normals
// and tangents. 0 means always perpendicular.
float worstPerpendicularity(const NormalMapper& mapNormal, const RandomModel& models, unsigned seed) {
  std::mt19937 rng(seed);
  float worst = 0.0f;
  for (int trial = 0; trial < 2000; ++trial) {
    const glm::mat4 m = models(rng);
    const glm::vec3 n = randomUnit(rng);
    const glm::vec3 t = glm::normalize(glm::cross(n, randomUnit(rng)));
    const glm::vec3 mn = glm::normalize(mapNormal(m, n));
    const glm::vec3 mt = glm::normalize(glm::vec3(m * glm::vec4(t, 0.0f)));
    worst = std::max(worst, std::abs(glm::dot(mn, mt)));
  }
  return worst;
}

glm::vec3 withNormalMatrix(const glm::mat4& m, const glm::vec3& n) {
  const auto nm = normalMatrixOf(m);
  EXPECT_TRUE(nm.has_value());
  return nm ? nm->apply(n) : glm::vec3(0.0f);
}

glm::vec3 withUpperThreeByThree(const glm::mat4& m, const glm::vec3& n) {
  return glm::mat3(m) * n;
}

TEST(NormalMatrix, StaysPerpendicularUnderNonUniformScale) {
  EXPECT_LT(worstPerpendicularity(withNormalMatrix, RandomModel{false}, 20240501u), 1e-4f);
}

TEST(NormalMatrix, StaysPerpendicularUnderMirroring) {
  EXPECT_LT(worstPerpendicularity(withNormalMatrix, RandomModel{true}, 20240502u), 1e-4f);
}

// The companion: the same check with M's upper 3×3 in place of the inverse
// transpose fails by a wide margin, so the property test above can fail.
TEST(NormalMatrix, UpperThreeByThreeOfModelBreaksPerpendicularity) {
  EXPECT_GT(worstPerpendicularity(withUpperThreeByThree, RandomModel{false}, 20240501u), 0.5f);
}

// Under a uniform scale and rotation the normal matrix is M's 3×3 divided by
// the scale squared: the same directions.
TEST(NormalMatrix, UniformScaleKeepsDirections) {
  const glm::mat4 m = composeModelMatrix({Rotate{33, {1, 1, 0}}, Scale{glm::vec3(3.0f)}});
  const auto n = normalMatrixOf(m);
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(matNear(n->m, glm::mat3(m) / 9.0f, kTol));
}

// --- Mirroring --------------------------------------------------------------

// transform.hpp chooses the inverse transpose (not the cofactor matrix) so an
// outward normal stays outward when the model is mirrored. Scale(−1,1,1):
// N = diag(−1,1,1). The cube's +x face (centre (1,0,0), normal (1,0,0)) lands
// at x = −1, whose outward normal is (−1,0,0) = N·(1,0,0).
TEST(NormalMatrix, MirroringKeepsOutwardNormalOutward) {
  const glm::mat4 m = composeModelMatrix({Scale{{-1, 1, 1}}});
  const auto n = normalMatrixOf(m);
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(matNear(n->m, rows3({-1, 0, 0, 0, 1, 0, 0, 0, 1}), kTol));
  EXPECT_TRUE(vecNear(glm::vec3(m * glm::vec4(1, 0, 0, 1)), {-1, 0, 0}, kTol));
  EXPECT_TRUE(vecNear(n->apply({1, 0, 0}), {-1, 0, 0}, kTol));
}

// The same for random mirrored models and every face of the cube: the mapped
// normal points from the mirrored cube's centre towards the mirrored face's
// centre. The cofactor matrix det·N, the other common choice, would point
// every one of them inwards; that is checked too, to show the choice matters.
TEST(NormalMatrix, MirroringKeepsEveryCubeFaceOutward) {
  std::mt19937 rng(7u);
  const glm::vec3 faceNormals[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  int mirroredModels = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const glm::mat4 m = RandomModel{true}(rng);
    const float det = glm::determinant(glm::mat3(m));
    if (det > 0.0f) {
      continue;
    }
    ++mirroredModels;
    const auto n = normalMatrixOf(m);
    ASSERT_TRUE(n.has_value());
    const glm::vec3 centre(m * glm::vec4(0, 0, 0, 1));
    for (const glm::vec3& face : faceNormals) {
      // The cube's face centre is its normal (the faces lie at ±1).
      const glm::vec3 outward = glm::vec3(m * glm::vec4(face, 1)) - centre;
      EXPECT_GT(glm::dot(n->apply(face), outward), 0.0f) << "trial " << trial;
      EXPECT_LT(glm::dot(det * n->apply(face), outward), 0.0f) << "cofactor, trial " << trial;
    }
  }
  EXPECT_GT(mirroredModels, 50);
}

// --- Singular matrices ------------------------------------------------------

TEST(NormalMatrix, ZeroScaleHasNone) {
  for (const glm::vec3 s : {glm::vec3(0, 1, 1), glm::vec3(1, 0, 1), glm::vec3(1, 1, 0), glm::vec3(0)}) {
    const glm::mat4 m = composeModelMatrix({Translate{{1, 2, 3}}, Rotate{30, {1, 0, 0}}, Scale{s}});
    EXPECT_FALSE(normalMatrixOf(m).has_value()) << glm::to_string(s);
    EXPECT_FALSE(inverseOf(m).has_value()) << glm::to_string(s);
  }
}

// A flat but non-zero matrix (two equal columns) is singular too.
TEST(NormalMatrix, RankDeficientMatrixHasNone) {
  const glm::mat4 m = rows4({1, 1, 0, 0, 2, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  EXPECT_FALSE(normalMatrixOf(m).has_value());
  EXPECT_FALSE(inverseOf(m).has_value());
}

// Singularity is judged relative to the matrix's size: a model in
// kilometres scaled down to metres, or the reverse, is not singular.
TEST(NormalMatrix, TinyAndHugeScalesAreNotSingular) {
  for (const float s : {1e-4f, 1e4f}) {
    const glm::mat4 m = composeModelMatrix({Scale{{s, 2 * s, 0.5f * s}}});
    EXPECT_TRUE(normalMatrixOf(m).has_value()) << s;
    EXPECT_TRUE(inverseOf(m).has_value()) << s;
  }
}

TEST(Inverse, TimesModelIsIdentity) {
  std::mt19937 rng(99u);
  for (int trial = 0; trial < 100; ++trial) {
    const glm::mat4 m = RandomModel{true}(rng);
    const auto inv = inverseOf(m);
    ASSERT_TRUE(inv.has_value());
    EXPECT_TRUE(matNear(*inv * m, glm::mat4(1.0f), 1e-4f)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace lightlab::transform_tests

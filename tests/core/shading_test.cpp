#include "lightlab/shading.hpp"
#include "lightlab/light.hpp"
#include "lightlab/material.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <vector>

namespace lightlab {
namespace {

using test::isFinite;
using test::vecNear;

constexpr float kTol = 1e-5f;

// The hand-worked scene shared by most cases below:
//
//   surface point p = (0,0,0), normal n = (0,0,1), eye e = (0,0,5)
//   v = normalize(e − p) = (0,0,1)
//
//   material: ka = (0.2,0.1,0), kd = (0.6,0.5,0.4), ks = (0.3,0.3,0.3), α = 2
//
//   point light at P = (0,3,4):  P − p = (0,3,4), d = 5, l = (0,0.6,0.8)
//     n·l = 0.8
//     Phong: r = 2(n·l)n − l = (0,0,1.6) − (0,0.6,0.8) = (0,−0.6,0.8)
//            r·v = 0.8, s^α = 0.8² = 0.64
//     Blinn: l + v = (0,0.6,1.8), |l + v| = √3.6, h = (0,1,3)/√10
//            n·h = 3/√10 = 0.948683, s^α = 9/10 = 0.9
//     angles: ∠(n,l) = acos 0.8 = 36.8699°, ∠(r,v) = 36.8699°,
//             ∠(n,h) = acos(3/√10) = 18.4349° (half of ∠(r,v): the slides'
//             coplanar case ψ = φ/2)
Material handMaterial() {
  Material m;
  m.ka = {0.2f, 0.1f, 0.0f};
  m.kd = {0.6f, 0.5f, 0.4f};
  m.ks = glm::vec3(0.3f);
  m.shininess = 2.0f;
  return m;
}

Light pointLight(glm::vec3 position) {
  Light l;
  l.type = LightType::Point;
  l.position = position;
  l.ambient = glm::vec3(0.2f);
  l.diffuse = glm::vec3(1.0f);
  l.specular = glm::vec3(1.0f);
  l.attenuation = {1, 0, 0};
  return l;
}

Light directionalLight(glm::vec3 direction) {
  Light l;
  l.type = LightType::Directional;
  l.direction = direction;
  l.ambient = glm::vec3(0.2f);
  l.diffuse = glm::vec3(1.0f);
  l.specular = glm::vec3(1.0f);
  return l;
}

ShadingInputs inputsFor(LightingModel model, const Material& material, const std::vector<Light>& lights,
                        glm::vec3 eye) {
  ShadingInputs in;
  in.model = model;
  in.material = &material;
  in.lights = lights;
  in.eye = eye;
  return in;
}

const glm::vec3 kOrigin(0.0f);
const glm::vec3 kUp(0, 0, 1);
const glm::vec3 kEye(0, 0, 5);

// Every number a result carries is finite, angles included.
void expectAllFinite(const ShadingResult& r) {
  EXPECT_TRUE(isFinite(r.n));
  EXPECT_TRUE(isFinite(r.v));
  EXPECT_TRUE(isFinite(r.unclamped));
  EXPECT_TRUE(isFinite(r.colour));
  for (std::size_t i = 0; i < r.lightCount; ++i) {
    const LightContribution& c = r.lights[i];
    SCOPED_TRACE("light " + std::to_string(i));
    EXPECT_TRUE(isFinite(c.l));
    EXPECT_TRUE(isFinite(c.r));
    EXPECT_TRUE(isFinite(c.h));
    for (const float f : {c.distance, c.attenuation, c.nDotL, c.rDotV, c.nDotH, c.specularBase, c.specularPower,
                          c.angleRVDeg(), c.angleNHDeg(), c.angleNLDeg()}) {
      EXPECT_TRUE(std::isfinite(f)) << f;
    }
    EXPECT_TRUE(isFinite(c.ambient));
    EXPECT_TRUE(isFinite(c.diffuse));
    EXPECT_TRUE(isFinite(c.specular));
  }
}

// --- Hand-computed values ---------------------------------------------------

// One point light, no attenuation (att = 1/(1 + 0·5 + 0·25) = 1), Phong:
//   ambient  = ka·La = (0.2,0.1,0)·0.2           = (0.04, 0.02, 0)
//   diffuse  = kd·Ld·n·l = (0.6,0.5,0.4)·0.8      = (0.48, 0.40, 0.32)
//   specular = ks·Ls·(r·v)^2 = 0.3·0.64           = (0.192, 0.192, 0.192)
//   colour   = (0.712, 0.612, 0.512)
TEST(Phong, MatchesHandComputationForOnePointLight) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{pointLight({0, 3, 4})};
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);

  EXPECT_TRUE(vecNear(res.n, {0, 0, 1}, kTol));
  EXPECT_TRUE(vecNear(res.v, {0, 0, 1}, kTol));
  ASSERT_EQ(res.lightCount, 1u);
  const LightContribution& c = res.lights[0];
  EXPECT_TRUE(vecNear(c.l, {0, 0.6f, 0.8f}, kTol));
  EXPECT_TRUE(vecNear(c.r, {0, -0.6f, 0.8f}, kTol));
  EXPECT_TRUE(vecNear(c.h, glm::vec3(0, 1, 3) / std::sqrt(10.0f), kTol));
  EXPECT_NEAR(c.distance, 5.0f, kTol);
  EXPECT_NEAR(c.attenuation, 1.0f, kTol);
  EXPECT_NEAR(c.nDotL, 0.8f, kTol);
  EXPECT_NEAR(c.rDotV, 0.8f, kTol);
  EXPECT_NEAR(c.nDotH, 3.0f / std::sqrt(10.0f), kTol);
  EXPECT_NEAR(c.specularBase, 0.8f, kTol);  // Phong uses r·v
  EXPECT_NEAR(c.specularPower, 0.64f, kTol);
  EXPECT_NEAR(c.angleNLDeg(), 36.869898f, 1e-3f);
  EXPECT_NEAR(c.angleRVDeg(), 36.869898f, 1e-3f);
  EXPECT_NEAR(c.angleNHDeg(), 18.434949f, 1e-3f);
  EXPECT_TRUE(vecNear(c.ambient, {0.04f, 0.02f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c.diffuse, {0.48f, 0.40f, 0.32f}, kTol));
  EXPECT_TRUE(vecNear(c.specular, glm::vec3(0.192f), kTol));
  EXPECT_TRUE(vecNear(res.colour, {0.712f, 0.612f, 0.512f}, kTol));
  EXPECT_TRUE(vecNear(res.unclamped, res.colour, kTol));
}

// Same scene, Blinn-Phong: specular = ks·Ls·(n·h)^2 = 0.3·0.9 = 0.27, so
//   colour = (0.04+0.48+0.27, 0.02+0.40+0.27, 0+0.32+0.27) = (0.79, 0.69, 0.59)
TEST(BlinnPhong, MatchesHandComputationForOnePointLight) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{pointLight({0, 3, 4})};
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, kEye), kOrigin, kUp);

  const LightContribution& c = res.lights[0];
  EXPECT_TRUE(vecNear(c.h, glm::vec3(0, 1, 3) / std::sqrt(10.0f), kTol));
  EXPECT_NEAR(c.nDotH, 0.9486833f, kTol);
  EXPECT_NEAR(c.specularBase, 0.9486833f, kTol);  // Blinn-Phong uses n·h
  EXPECT_NEAR(c.specularPower, 0.9f, kTol);
  EXPECT_NEAR(c.rDotV, 0.8f, kTol);  // still reported for the slides' angle display
  EXPECT_TRUE(vecNear(c.ambient, {0.04f, 0.02f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c.diffuse, {0.48f, 0.40f, 0.32f}, kTol));
  EXPECT_TRUE(vecNear(c.specular, glm::vec3(0.27f), kTol));
  EXPECT_TRUE(vecNear(res.colour, {0.79f, 0.69f, 0.59f}, kTol));
}

// Attenuation [a,b,c] = [0.5, 0.2, 0.02] at d = 5:
//   a + b·d + c·d² = 0.5 + 1.0 + 0.5 = 2, att = 0.5
// It scales diffuse and specular but not ambient (the contract puts ka·La
// outside att):
//   Phong: (0.04,0.02,0) + 0.5·(0.48,0.40,0.32) + 0.5·0.192
//        = (0.04+0.24+0.096, 0.02+0.20+0.096, 0+0.16+0.096) = (0.376, 0.316, 0.256)
//   Blinn: (0.04,0.02,0) + 0.5·(0.48,0.40,0.32) + 0.5·0.27
//        = (0.415, 0.355, 0.295)
TEST(Phong, AttenuationScalesDiffuseAndSpecularNotAmbient) {
  const Material mat = handMaterial();
  Light light = pointLight({0, 3, 4});
  light.attenuation = {0.5f, 0.2f, 0.02f};
  const std::vector<Light> lights{light};
  EXPECT_NEAR(attenuationFactor(light, 5.0f), 0.5f, kTol);

  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);
  const LightContribution& c = res.lights[0];
  EXPECT_NEAR(c.distance, 5.0f, kTol);
  EXPECT_NEAR(c.attenuation, 0.5f, kTol);
  EXPECT_NEAR(c.specularPower, 0.64f, kTol);  // the lobe itself is not attenuated
  EXPECT_TRUE(vecNear(c.ambient, {0.04f, 0.02f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c.diffuse, {0.24f, 0.20f, 0.16f}, kTol));
  EXPECT_TRUE(vecNear(c.specular, glm::vec3(0.096f), kTol));
  EXPECT_TRUE(vecNear(res.colour, {0.376f, 0.316f, 0.256f}, kTol));
}

TEST(BlinnPhong, AttenuationScalesDiffuseAndSpecularNotAmbient) {
  const Material mat = handMaterial();
  Light light = pointLight({0, 3, 4});
  light.attenuation = {0.5f, 0.2f, 0.02f};
  const std::vector<Light> lights{light};
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, kEye), kOrigin, kUp);
  EXPECT_NEAR(res.lights[0].attenuation, 0.5f, kTol);
  EXPECT_TRUE(vecNear(res.lights[0].specular, glm::vec3(0.135f), kTol));
  EXPECT_TRUE(vecNear(res.colour, {0.415f, 0.355f, 0.295f}, kTol));
}

// Three lights, coloured, one of each kind and one behind the surface:
//   L1 point (0,3,4), att [1,0,0], La 0.2, Ld (1,0.5,0.25), Ls 1
//      ambient (0.04,0.02,0), diffuse kd·Ld·0.8 = (0.48,0.20,0.08)
//      Phong spec 0.3·0.64 = 0.192;  Blinn spec 0.3·0.9 = 0.27
//   L2 directional, direction (0,0,2) (not unit: l = (0,0,1)), La 0.1, Ld 0.5, Ls 0.5
//      n·l = 1, r = (0,0,1), r·v = 1, h = (0,0,1), n·h = 1, att = 1, d = 0
//      ambient (0.02,0.01,0), diffuse kd·0.5 = (0.3,0.25,0.2), spec 0.3·0.5·1 = 0.15
//   L3 point (0,0,−2) behind the surface, att [1,0,0.25]: d = 2, att = 1/(1+1) = 0.5
//      l = (0,0,−1), n·l = −1: no diffuse, no specular; ambient (0.02,0.01,0)
//      r = 2(−1)(0,0,1) − (0,0,−1) = (0,0,−1), r·v = −1
//   Phong sum: R 0.04+0.48+0.192 + 0.02+0.3+0.15 + 0.02 = 1.202 → clamped to 1
//              G 0.02+0.20+0.192 + 0.01+0.25+0.15 + 0.01 = 0.832
//              B 0   +0.08+0.192 + 0   +0.2 +0.15 + 0    = 0.622
//   Blinn sum: R 1.202 + 0.078 = 1.28 → 1, G 0.832 + 0.078 = 0.91, B 0.622 + 0.078 = 0.70
std::vector<Light> threeLights() {
  Light l1 = pointLight({0, 3, 4});
  l1.diffuse = {1.0f, 0.5f, 0.25f};
  Light l2 = directionalLight({0, 0, 2});
  l2.ambient = glm::vec3(0.1f);
  l2.diffuse = glm::vec3(0.5f);
  l2.specular = glm::vec3(0.5f);
  Light l3 = pointLight({0, 0, -2});
  l3.ambient = glm::vec3(0.1f);
  l3.attenuation = {1, 0, 0.25f};
  return {l1, l2, l3};
}

TEST(Phong, SumsSeveralLightsPerChannel) {
  const Material mat = handMaterial();
  const std::vector<Light> lights = threeLights();
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);
  ASSERT_EQ(res.lightCount, 3u);

  const LightContribution& c1 = res.lights[0];
  EXPECT_TRUE(vecNear(c1.ambient, {0.04f, 0.02f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c1.diffuse, {0.48f, 0.20f, 0.08f}, kTol));
  EXPECT_TRUE(vecNear(c1.specular, glm::vec3(0.192f), kTol));

  const LightContribution& c2 = res.lights[1];
  EXPECT_TRUE(vecNear(c2.l, {0, 0, 1}, kTol));
  EXPECT_TRUE(vecNear(c2.r, {0, 0, 1}, kTol));
  EXPECT_TRUE(vecNear(c2.h, {0, 0, 1}, kTol));
  EXPECT_EQ(c2.distance, 0.0f);
  EXPECT_EQ(c2.attenuation, 1.0f);
  EXPECT_NEAR(c2.nDotL, 1.0f, kTol);
  EXPECT_NEAR(c2.rDotV, 1.0f, kTol);
  EXPECT_NEAR(c2.angleRVDeg(), 0.0f, 0.05f);
  EXPECT_TRUE(vecNear(c2.ambient, {0.02f, 0.01f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c2.diffuse, {0.3f, 0.25f, 0.2f}, kTol));
  EXPECT_TRUE(vecNear(c2.specular, glm::vec3(0.15f), kTol));

  const LightContribution& c3 = res.lights[2];
  EXPECT_TRUE(vecNear(c3.l, {0, 0, -1}, kTol));
  EXPECT_TRUE(vecNear(c3.r, {0, 0, -1}, kTol));
  EXPECT_NEAR(c3.distance, 2.0f, kTol);
  EXPECT_NEAR(c3.attenuation, 0.5f, kTol);
  EXPECT_NEAR(c3.nDotL, -1.0f, kTol);
  EXPECT_NEAR(c3.rDotV, -1.0f, kTol);
  EXPECT_NEAR(c3.angleNLDeg(), 180.0f, 0.05f);
  EXPECT_EQ(c3.specularPower, 0.0f);
  EXPECT_TRUE(vecNear(c3.ambient, {0.02f, 0.01f, 0.0f}, kTol));
  EXPECT_TRUE(vecNear(c3.diffuse, glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(c3.specular, glm::vec3(0.0f), 0.0f));

  EXPECT_TRUE(vecNear(res.unclamped, {1.202f, 0.832f, 0.622f}, kTol));
  EXPECT_TRUE(vecNear(res.colour, {1.0f, 0.832f, 0.622f}, kTol));
}

TEST(BlinnPhong, SumsSeveralLightsPerChannel) {
  const Material mat = handMaterial();
  const std::vector<Light> lights = threeLights();
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, kEye), kOrigin, kUp);
  ASSERT_EQ(res.lightCount, 3u);
  EXPECT_TRUE(vecNear(res.lights[0].specular, glm::vec3(0.27f), kTol));
  EXPECT_TRUE(vecNear(res.lights[1].specular, glm::vec3(0.15f), kTol));
  EXPECT_TRUE(vecNear(res.lights[2].specular, glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(res.unclamped, {1.28f, 0.91f, 0.70f}, kTol));
  EXPECT_TRUE(vecNear(res.colour, {1.0f, 0.91f, 0.70f}, kTol));
}

// The normal passed in need not be unit length; a surface point away from
// the origin with a tilted normal gives the same numbers as the rotated
// hand scene. Here everything is the first case moved by (1,2,3) and with
// n given as (0,0,3).
TEST(Phong, NormalisesTheGivenNormalAndUsesRelativePositions) {
  const Material mat = handMaterial();
  const glm::vec3 offset(1, 2, 3);
  const std::vector<Light> lights{pointLight(glm::vec3(0, 3, 4) + offset)};
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye + offset), offset, {0, 0, 3});
  EXPECT_TRUE(vecNear(res.n, {0, 0, 1}, kTol));
  EXPECT_TRUE(vecNear(res.colour, {0.712f, 0.612f, 0.512f}, kTol));
}

TEST(Shading, ShadeColourEqualsShadeResultColour) {
  const Material mat = handMaterial();
  const std::vector<Light> lights = threeLights();
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    const ShadingInputs in = inputsFor(model, mat, lights, {1, -2, 4});
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(1, 1, 1), glm::vec3(0.2f, -0.5f, 0.3f)}) {
      EXPECT_TRUE(vecNear(shadeColour(in, {0.1f, 0.2f, 0.0f}, n), shade(in, {0.1f, 0.2f, 0.0f}, n).colour, 0.0f));
    }
  }
}

// At most kMaxLights lights are used.
TEST(Shading, UsesAtMostEightLights) {
  const Material mat = handMaterial();
  const std::vector<Light> lights(10, directionalLight({0, 0, 1}));
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);
  EXPECT_EQ(res.lightCount, kMaxLights);
}

// --- The highlight ------------------------------------------------------------

// The light is behind the surface (n·l < 0) and the eye is behind it too, at
// the mirror direction: r = 2(n·l)n − l would give r·v > 0, so a naive
// max(r·v,0)^α would light a surface that faces away. The contract says no.
//   n = (0,0,1), l = normalize(0,3,−4) = (0,0.6,−0.8), n·l = −0.8
//   r = 2(−0.8)(0,0,1) − (0,0.6,−0.8) = (0,−0.6,−0.8)
//   eye at 5·r: v = r, r·v = 1
TEST(Phong, NoHighlightWhenLightBehindSurface) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{pointLight({0, 3, -4})};
  const ShadingResult res =
      shade(inputsFor(LightingModel::Phong, mat, lights, 5.0f * glm::vec3(0, -0.6f, -0.8f)), kOrigin, kUp);
  const LightContribution& c = res.lights[0];
  EXPECT_NEAR(c.nDotL, -0.8f, kTol);
  EXPECT_TRUE(vecNear(c.r, {0, -0.6f, -0.8f}, kTol));
  EXPECT_NEAR(c.rDotV, 1.0f, kTol);  // the trap: r·v is positive
  EXPECT_EQ(c.specularPower, 0.0f);
  EXPECT_TRUE(vecNear(c.specular, glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(c.diffuse, glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(res.colour, c.ambient, kTol));
}

// Blinn-Phong's trap: a directional light behind the surface, grazing enough
// that the halfway vector still leans to the front.
//   l = normalize(3,0,−4) = (0.6,0,−0.8), n·l = −0.8, v = (0,0,1)
//   l + v = (0.6,0,0.2), h = (3,0,1)/√10, n·h = 1/√10 ≈ 0.316 > 0
// so a naive max(n·h,0)^2 would give 0.1; the contract gives 0.
TEST(BlinnPhong, NoHighlightWhenLightBehindSurface) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{directionalLight({3, 0, -4})};
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, kEye), kOrigin, kUp);
  const LightContribution& c = res.lights[0];
  EXPECT_NEAR(c.nDotL, -0.8f, kTol);
  EXPECT_TRUE(vecNear(c.h, glm::vec3(3, 0, 1) / std::sqrt(10.0f), kTol));
  EXPECT_NEAR(c.nDotH, 1.0f / std::sqrt(10.0f), kTol);  // the trap: n·h is positive
  EXPECT_EQ(c.specularPower, 0.0f);
  EXPECT_TRUE(vecNear(c.specular, glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(res.colour, c.ambient, kTol));
}

// Exactly grazing light (n·l = 0) gives no highlight either: the contract's
// condition is n·l > 0.
TEST(Phong, NoHighlightAtGrazingLight) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{directionalLight({1, 0, 0})};
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, {5, 0, 0}), kOrigin, kUp);
  EXPECT_EQ(res.lights[0].nDotL, 0.0f);
  EXPECT_EQ(res.lights[0].specularPower, 0.0f);
}

// A very bright light: 4·(0.712…) exceeds 1 in every channel; the colour is
// clamped to 1, the unclamped sum is kept for the breakdown, and 8-bit output
// is round(255·clamp(c)).
TEST(Shading, ClampsColourToUnitRange) {
  const Material mat = handMaterial();
  Light bright = pointLight({0, 3, 4});
  bright.ambient = glm::vec3(4.0f * 0.2f);
  bright.diffuse = glm::vec3(4.0f);
  bright.specular = glm::vec3(4.0f);
  const std::vector<Light> lights{bright};
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);
  // 4 × (0.712, 0.612, 0.512) = (2.848, 2.448, 2.048)
  EXPECT_TRUE(vecNear(res.unclamped, {2.848f, 2.448f, 2.048f}, 1e-4f));
  EXPECT_TRUE(vecNear(res.colour, glm::vec3(1.0f), 0.0f));

  // A negative light (possible from code, not from files) clamps at 0.
  Light negative = pointLight({0, 3, 4});
  negative.ambient = glm::vec3(-1.0f);
  negative.diffuse = glm::vec3(-1.0f);
  const std::vector<Light> negLights{negative};
  const ShadingResult neg = shade(inputsFor(LightingModel::Phong, mat, negLights, kEye), kOrigin, kUp);
  EXPECT_LT(neg.unclamped.x, 0.0f);
  EXPECT_GE(neg.colour.x, 0.0f);
  EXPECT_EQ(neg.colour.x, 0.0f);
}

TEST(Shading, EightBitValueIsRoundedClampedChannel) {
  EXPECT_EQ(toUnorm8(0.0f), 0);
  EXPECT_EQ(toUnorm8(1.0f), 255);
  EXPECT_EQ(toUnorm8(1.202f), 255);
  EXPECT_EQ(toUnorm8(-0.3f), 0);
  EXPECT_EQ(toUnorm8(0.5f), 128);    // 127.5 rounds up
  EXPECT_EQ(toUnorm8(0.832f), 212);  // 212.16
  EXPECT_EQ(toUnorm8(0.622f), 159);  // 158.61
  EXPECT_EQ(toUnorm8(0.2f), 51);     // 51.0: no gamma
}

// α = 10000 (the largest allowed): no NaN or infinity anywhere, the exact
// mirror direction still gives s^α = 1, and the lobe is tiny: Phong's half
// intensity is at acos(2^(−1/10000)) ≈ 0.67°, so at 1° off the highlight is
// below one half (cos(1°)^10000 = e^(10000·ln cos 1°) ≈ e^(−1.52) ≈ 0.22)
// and at 5° it is below 1e-10 (≈ e^(−38)).
TEST(Phong, LargeExponentGivesTinyHighlightAndNoNaN) {
  Material mat = handMaterial();
  mat.shininess = 10000.0f;
  const std::vector<Light> lights{directionalLight({0, 0, 1})};  // r = n
  const auto atDeg = [&](float deg) {
    const float a = glm::radians(deg);
    return shade(inputsFor(LightingModel::Phong, mat, lights, 5.0f * glm::vec3(std::sin(a), 0, std::cos(a))), kOrigin,
                 kUp);
  };
  EXPECT_NEAR(atDeg(0.0f).lights[0].specularPower, 1.0f, 1e-4f);
  EXPECT_LT(atDeg(1.0f).lights[0].specularPower, 0.5f);
  EXPECT_NEAR(atDeg(1.0f).lights[0].specularPower, 0.218f, 0.01f);
  EXPECT_GT(atDeg(0.3f).lights[0].specularPower, 0.5f);
  EXPECT_LT(atDeg(5.0f).lights[0].specularPower, 1e-10f);
  for (float deg = 0.0f; deg <= 90.0f; deg += 0.25f) {
    const ShadingResult r = atDeg(deg);
    expectAllFinite(r);
    EXPECT_GE(r.lights[0].specularPower, 0.0f);
  }
}

// Blinn-Phong at α = 10000 with the light along n: h sits halfway between n
// and v, so at a viewing angle φ from r = n, n·h = cos(φ/2).
//   φ = 1°:  cos(0.5°)^10000 = e^(10000·ln cos 0.5°) ≈ e^(−0.381) ≈ 0.683
//   φ = 2°:  cos(1°)^10000 ≈ e^(−1.52) ≈ 0.218
//   φ = 10°: cos(5°)^10000 ≈ e^(−38.1) < 1e-10
TEST(BlinnPhong, LargeExponentGivesTinyHighlightAndNoNaN) {
  Material mat = handMaterial();
  mat.shininess = 10000.0f;
  const std::vector<Light> lights{directionalLight({0, 0, 1})};
  const auto atDeg = [&](float deg) {
    const float a = glm::radians(deg);
    return shade(inputsFor(LightingModel::BlinnPhong, mat, lights, 5.0f * glm::vec3(std::sin(a), 0, std::cos(a))),
                 kOrigin, kUp);
  };
  EXPECT_NEAR(atDeg(0.0f).lights[0].specularPower, 1.0f, 1e-4f);
  EXPECT_NEAR(atDeg(1.0f).lights[0].specularPower, 0.683f, 0.01f);
  EXPECT_NEAR(atDeg(2.0f).lights[0].specularPower, 0.218f, 0.01f);
  EXPECT_LT(atDeg(10.0f).lights[0].specularPower, 1e-10f);
  for (float deg = 0.0f; deg <= 90.0f; deg += 0.25f) {
    const ShadingResult r = atDeg(deg);
    expectAllFinite(r);
    EXPECT_GE(r.lights[0].specularPower, 0.0f);
  }
}

// α = 0: s^0 = 1, a flat lobe, even where s = 0 (r·v < 0, and GLSL's pow(0,0)
// would be undefined). With the eye at (0,5,0.5) r·v < 0.
// The n·l > 0 condition still holds.
//   specular = ks·Ls·1 = 0.3 in every channel
TEST(Phong, ZeroExponentGivesFlatLobe) {
  Material mat = handMaterial();
  mat.shininess = 0.0f;
  const std::vector<Light> lights{pointLight({0, 3, 4})};
  for (const glm::vec3 eye : {kEye, glm::vec3(0, 5, 0.5f), glm::vec3(0, -0.6f, 0.8f) * 5.0f}) {
    const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, eye), kOrigin, kUp);
    EXPECT_EQ(res.lights[0].specularPower, 1.0f) << glm::to_string(eye);
    EXPECT_TRUE(vecNear(res.lights[0].specular, glm::vec3(0.3f), kTol));
    expectAllFinite(res);
  }
  // r·v < 0 for the eye at (0,5,0.5): r = (0,−0.6,0.8), v ∝ (0,5,0.5), r·v ∝ −3 + 0.4
  const ShadingResult below = shade(inputsFor(LightingModel::Phong, mat, lights, {0, 5, 0.5f}), kOrigin, kUp);
  EXPECT_LT(below.lights[0].rDotV, 0.0f);
  EXPECT_EQ(below.lights[0].specularBase, 0.0f);

  // Light behind: still no highlight.
  const std::vector<Light> behind{pointLight({0, 3, -4})};
  const ShadingResult back = shade(inputsFor(LightingModel::Phong, mat, behind, kEye), kOrigin, kUp);
  EXPECT_EQ(back.lights[0].specularPower, 0.0f);
}

TEST(BlinnPhong, ZeroExponentGivesFlatLobe) {
  Material mat = handMaterial();
  mat.shininess = 0.0f;
  const std::vector<Light> lights{pointLight({0, 3, 4})};
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, kEye), kOrigin, kUp);
  EXPECT_EQ(res.lights[0].specularPower, 1.0f);
}

// --- Degenerate input never gives NaN ----------------------------------------

TEST(Shading, ZeroNormalGivesAmbientOnlyAndNoNaN) {
  const Material mat = handMaterial();
  const std::vector<Light> lights = threeLights();
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    const ShadingResult res = shade(inputsFor(model, mat, lights, kEye), kOrigin, glm::vec3(0.0f));
    expectAllFinite(res);
    EXPECT_TRUE(vecNear(res.n, glm::vec3(0.0f), 0.0f));
    // Ambient of the three lights: (0.04+0.02+0.02, 0.02+0.01+0.01, 0)
    EXPECT_TRUE(vecNear(res.colour, {0.08f, 0.04f, 0.0f}, kTol));
    EXPECT_TRUE(vecNear(shadeColour(inputsFor(model, mat, lights, kEye), kOrigin, glm::vec3(0.0f)), res.colour, 0.0f));
  }
}

// The eye on the surface point: v is undefined and taken as 0, so r·v = 0
// and, for α > 0, no highlight; diffuse is unaffected.
TEST(Shading, EyeOnSurfacePointGivesNoNaN) {
  const Material mat = handMaterial();
  const std::vector<Light> lights = threeLights();
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    const ShadingResult res = shade(inputsFor(model, mat, lights, kOrigin), kOrigin, kUp);
    expectAllFinite(res);
    EXPECT_TRUE(vecNear(res.v, glm::vec3(0.0f), 0.0f));
    EXPECT_TRUE(vecNear(res.lights[0].diffuse, {0.48f, 0.20f, 0.08f}, kTol));
  }
}

// A point light exactly at the surface point: l is undefined and taken as 0,
// d = 0, att = 1/a; only ambient remains.
TEST(Shading, LightAtSurfacePointGivesNoNaN) {
  const Material mat = handMaterial();
  Light atPoint = pointLight(kOrigin);
  atPoint.attenuation = {0.5f, 1, 1};
  const std::vector<Light> lights{atPoint};
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    const ShadingResult res = shade(inputsFor(model, mat, lights, kEye), kOrigin, kUp);
    expectAllFinite(res);
    const LightContribution& c = res.lights[0];
    EXPECT_TRUE(vecNear(c.l, glm::vec3(0.0f), 0.0f));
    EXPECT_EQ(c.distance, 0.0f);
    EXPECT_NEAR(c.attenuation, 2.0f, kTol);
    EXPECT_TRUE(vecNear(res.colour, {0.04f, 0.02f, 0.0f}, kTol));
  }
}

TEST(Shading, ZeroLengthLightDirectionGivesNoNaN) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{directionalLight(glm::vec3(0.0f))};
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    const ShadingResult res = shade(inputsFor(model, mat, lights, kEye), kOrigin, kUp);
    expectAllFinite(res);
    EXPECT_TRUE(vecNear(res.lights[0].l, glm::vec3(0.0f), 0.0f));
    EXPECT_TRUE(vecNear(res.colour, {0.04f, 0.02f, 0.0f}, kTol));
  }
}

// Light and eye exactly opposite (l = −v, the eye behind the surface): h =
// normalize(0) is undefined and taken as 0. When l + v is only zero up to
// rounding, h is a unit vector in some direction, still finite.
TEST(BlinnPhong, OppositeLightAndEyeGivesNoNaN) {
  const Material mat = handMaterial();
  const std::vector<Light> lights{directionalLight({0, 0, 1})};
  const ShadingResult res = shade(inputsFor(LightingModel::BlinnPhong, mat, lights, {0, 0, -5}), kOrigin, kUp);
  expectAllFinite(res);
  EXPECT_TRUE(vecNear(res.lights[0].h, glm::vec3(0.0f), 0.0f));

  const std::vector<Light> tilted{directionalLight({0, 1, 1})};
  const ShadingResult rounded = shade(inputsFor(LightingModel::BlinnPhong, mat, tilted, {0, -5, -5}), kOrigin, kUp);
  expectAllFinite(rounded);
  const float len = glm::length(rounded.lights[0].h);
  EXPECT_TRUE(len == 0.0f || std::abs(len - 1.0f) < 1e-5f) << len;
}

TEST(Attenuation, AllZeroCoefficientsGiveZeroNotInfinity) {
  Light light = pointLight({0, 3, 4});
  light.attenuation = glm::vec3(0.0f);
  EXPECT_EQ(attenuationFactor(light, 5.0f), 0.0f);
  EXPECT_EQ(attenuationFactor(light, 0.0f), 0.0f);
  const Material mat = handMaterial();
  const std::vector<Light> lights{light};
  const ShadingResult res = shade(inputsFor(LightingModel::Phong, mat, lights, kEye), kOrigin, kUp);
  expectAllFinite(res);
  EXPECT_TRUE(vecNear(res.colour, {0.04f, 0.02f, 0.0f}, kTol));
  // Only a constant term and a light on the point: 1/(0 + 0 + 0) as well.
  light.attenuation = {0, 1, 1};
  EXPECT_EQ(attenuationFactor(light, 0.0f), 0.0f);
}

// 1/(a + b·d + c·d²) by hand: [1, 0.5, 0.25] at d = 2 is 1/(1 + 1 + 1) = 1/3.
TEST(Attenuation, MatchesFormula) {
  Light light = pointLight({0, 0, 0});
  light.attenuation = {1, 0.5f, 0.25f};
  EXPECT_NEAR(attenuationFactor(light, 2.0f), 1.0f / 3.0f, 1e-7f);
  EXPECT_NEAR(attenuationFactor(light, 0.0f), 1.0f, 1e-7f);
}

TEST(Attenuation, DirectionalLightIsNotAttenuated) {
  Light light = directionalLight({0, 0, 1});
  light.attenuation = {0, 0, 5};
  EXPECT_EQ(attenuationFactor(light, 100.0f), 1.0f);
}

TEST(SafeNormalize, ZeroGivesZeroAndOtherwiseUnit) {
  EXPECT_TRUE(vecNear(safeNormalize(glm::vec3(0.0f)), glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(safeNormalize(glm::vec3(1e-30f)), glm::vec3(0.0f), 0.0f));
  EXPECT_TRUE(vecNear(safeNormalize({3, 0, 4}), {0.6f, 0, 0.8f}, 1e-7f));
}

}  // namespace
}  // namespace lightlab

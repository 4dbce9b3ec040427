#include "lightlab/exponent_match.hpp"
#include "lightlab/light.hpp"
#include "lightlab/material.hpp"
#include "lightlab/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace lightlab {
namespace {

constexpr double kExponents[] = {0.25, 0.5, 1, 2, 3, 8, 10, 32, 100, 128, 500, 1000, 10000};

// Phong's half-intensity angle worked out here from its definition rather
// than from the library: (cos φ0)^e = 1/2 ⇔ φ0 = acos(2^(−1/e)).
double halfIntensityAngle(double e) {
  return std::acos(std::pow(0.5, 1.0 / e));
}

// The e' where (cos(φ0/2))^e' = 1/2, by bisection: f(e') = c^e' − 1/2 falls
// monotonically in e' for 0 < c < 1.
double bisectMatchedExponent(double phongExponent) {
  const double c = std::cos(halfIntensityAngle(phongExponent) / 2.0);
  double lo = 0.0, hi = 1e7;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::pow(c, mid) > 0.5 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ExponentMatch, HalfIntensityAngleHalvesPhong) {
  for (const double e : kExponents) {
    const double phi0 = phongHalfIntensityAngle(e);
    EXPECT_NEAR(std::pow(std::cos(phi0), e), 0.5, 1e-12) << "e = " << e;
    EXPECT_NEAR(phi0, halfIntensityAngle(e), 1e-12) << "e = " << e;
  }
  // e = 1: cos φ0 = 1/2, φ0 = 60°.
  EXPECT_NEAR(phongHalfIntensityAngle(1.0), std::numbers::pi / 3.0, 1e-12);
}

TEST(ExponentMatch, AgreesWithNumericSolve) {
  for (const double e : kExponents) {
    const double expected = bisectMatchedExponent(e);
    EXPECT_NEAR(matchedBlinnPhongExponent(e), expected, 1e-9 * expected) << "e = " << e;
  }
}

// The slides: e = 1 → 4.819, 8 → 32.708, 32 → 128.697. By hand for e = 1:
// φ0 = 60°, ψ = 30°, e' = ln(1/2)/ln(cos 30°) = −0.693147/−0.143841 = 4.8188.
TEST(ExponentMatch, SlidesValues) {
  EXPECT_NEAR(matchedBlinnPhongExponent(1.0), 4.819, 5e-4);
  EXPECT_NEAR(matchedBlinnPhongExponent(8.0), 32.708, 5e-4);
  EXPECT_NEAR(matchedBlinnPhongExponent(32.0), 128.697, 5e-4);
}

// At ψ = φ0/2 the Blinn-Phong lobe with e' is at one half, as Phong's is at φ0.
TEST(ExponentMatch, HalfWidthEqualsPhong) {
  for (const double e : kExponents) {
    const double matched = matchedBlinnPhongExponent(e);
    const double psi = phongHalfIntensityAngle(e) / 2.0;
    EXPECT_NEAR(std::pow(std::cos(psi), matched), 0.5, 1e-9) << "e = " << e;
  }
}

// e' ≈ 4e + ln 2, within 0.15 for every e ≥ 1 (exponent_match.hpp), and
// closer the larger e is (at e = 1 the gap is 4.8188 − 4.6931 = 0.126).
TEST(ExponentMatch, CloseToFourTimesPlusLnTwo) {
  double previousGap = 1.0;
  for (double e = 1.0; e <= 20000.0; e *= 1.1) {
    const double gap = matchedBlinnPhongExponent(e) - (4.0 * e + std::numbers::ln2);
    EXPECT_LT(std::abs(gap), 0.15) << "e = " << e;
    EXPECT_GT(gap, 0.0) << "e = " << e;
    EXPECT_LT(gap, previousGap) << "e = " << e;
    previousGap = gap;
  }
  EXPECT_NEAR(matchedBlinnPhongExponent(1.0) - (4.0 + std::numbers::ln2), 0.1257, 1e-3);
}

TEST(ExponentMatch, FlatLobeMatchesFlatLobe) {
  EXPECT_EQ(matchedBlinnPhongExponent(0.0), 0.0);
  EXPECT_EQ(matchedBlinnPhongExponent(-3.0), 0.0);
}

// The same match seen through the shading code: a directional light along n
// (so r = n) and the eye at Phong's half-intensity angle from r gives s^α =
// 1/2 for Phong with e and for Blinn-Phong with e' (there ψ = φ0/2, the
// coplanar case of the slides).
TEST(ExponentMatch, ShadeGivesHalfIntensityForBothModels) {
  for (const double e : {1.0, 8.0, 32.0, 128.0}) {
    const auto phi0 = static_cast<float>(phongHalfIntensityAngle(e));
    Material phongMat;
    phongMat.shininess = static_cast<float>(e);
    Material blinnMat;
    blinnMat.shininess = static_cast<float>(matchedBlinnPhongExponent(e));
    Light light;
    light.type = LightType::Directional;
    light.direction = {0, 0, 1};
    const std::vector<Light> lights{light};
    ShadingInputs in;
    in.lights = lights;
    in.eye = {std::sin(phi0), 0.0f, std::cos(phi0)};

    in.model = LightingModel::Phong;
    in.material = &phongMat;
    const ShadingResult phong = shade(in, {0, 0, 0}, {0, 0, 1});
    in.model = LightingModel::BlinnPhong;
    in.material = &blinnMat;
    const ShadingResult blinn = shade(in, {0, 0, 0}, {0, 0, 1});

    EXPECT_NEAR(phong.lights[0].specularPower, 0.5f, 1e-3f) << "e = " << e;
    EXPECT_NEAR(blinn.lights[0].specularPower, 0.5f, 1e-3f) << "e = " << e;
    EXPECT_NEAR(blinn.lights[0].angleNHDeg(), 0.5f * phong.lights[0].angleRVDeg(), 1e-2f) << "e = " << e;
  }
}

}  // namespace
}  // namespace lightlab

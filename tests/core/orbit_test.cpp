// --orbit: a point turned about a vertical line keeps its height and distance.

#include "lightlab/orbit.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/vec2.hpp>

#include <gtest/gtest.h>

namespace lightlab {
namespace {

constexpr float kPi = glm::pi<float>();

TEST(Orbit, FrameZeroIsTheSceneAsWrittenAndOneTurnIsNFrames) {
  EXPECT_EQ(orbitAngle(0, 8), 0.0f);
  EXPECT_FLOAT_EQ(orbitAngle(2, 8), kPi / 2.0f);
  EXPECT_FLOAT_EQ(orbitAngle(7, 8), 2.0f * kPi * 7.0f / 8.0f);
  const glm::vec3 p{0.0f, 3.0f, 4.0f};
  EXPECT_EQ(orbitAbout(p, glm::vec3(0.0f), glm::vec3(0, 1, 0), orbitAngle(0, 8)), p);
}

TEST(Orbit, KeepsHeightAndDistanceFromTheAxis) {
  const glm::vec3 centre{1.0f, -2.0f, 0.5f};
  const glm::vec3 p{0.0f, 3.0f, 4.0f};
  const float radius = glm::length(glm::vec2(p.x - centre.x, p.z - centre.z));
  for (int i = 0; i < 12; ++i) {
    const glm::vec3 q = orbitAbout(p, centre, glm::vec3(0, 2, 0), orbitAngle(i, 12));
    EXPECT_FLOAT_EQ(q.y, p.y);
    EXPECT_NEAR(glm::length(glm::vec2(q.x - centre.x, q.z - centre.z)), radius, 1e-5f);
  }
}

TEST(Orbit, TurnsCounterClockwiseSeenFromAbove) {
  // +z turned a quarter about +y is +x (right-handed).
  const glm::vec3 q = orbitAbout(glm::vec3(0, 0, 1), glm::vec3(0.0f), glm::vec3(0, 1, 0), kPi / 2.0f);
  EXPECT_NEAR(q.x, 1.0f, 1e-6f);
  EXPECT_NEAR(q.z, 0.0f, 1e-6f);
  const glm::vec3 half = orbitAbout(glm::vec3(2, 5, 0), glm::vec3(0.0f), glm::vec3(0, 1, 0), kPi);
  EXPECT_NEAR(half.x, -2.0f, 1e-6f);
  EXPECT_NEAR(half.y, 5.0f, 1e-6f);
}

TEST(Orbit, ZeroAxisLeavesThePoint) {
  const glm::vec3 p{1, 2, 3};
  EXPECT_EQ(orbitAbout(p, glm::vec3(0.0f), glm::vec3(0.0f), 1.0f), p);
}

}  // namespace
}  // namespace lightlab

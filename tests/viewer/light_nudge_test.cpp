// The arrow keys' light moves, checked where the light's marker lands on
// screen: a press to the right moves it right, up moves it up, nearer brings
// it towards the eye, for point and directional lights alike.
#include "viewer/light_nudge.hpp"
#include "viewer/camera_control.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace lightlab {
namespace light_nudge_tests {
namespace {

Camera frontCamera() {
  Camera c;
  c.eye = {0.0f, 0.0f, 10.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  return c;
}

TEST(LightNudgeTest, APointLightStepsAlongTheViewsAxesByATwentiethOfTheCameraDistance) {
  Light light;
  light.position = {1.0f, 2.0f, 3.0f};
  const Camera camera = frontCamera();
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Right).position.x, 1.5f, 1e-5f);
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Left).position.x, 0.5f, 1e-5f);
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Up).position.y, 2.5f, 1e-5f);
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Down).position.y, 1.5f, 1e-5f);
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Nearer).position.z, 3.5f, 1e-5f) << "towards the eye at z 10";
  EXPECT_NEAR(nudgeLight(light, camera, LightNudge::Farther).position.z, 2.5f, 1e-5f);
}

TEST(LightNudgeTest, TheStepsFollowTheCameraWhenItHasOrbited) {
  // Seen from +x, the view's right is -z.
  Camera camera = frontCamera();
  camera.eye = {10.0f, 0.0f, 0.0f};
  Light light;
  light.position = {0.0f, 0.0f, 0.0f};
  const Light moved = nudgeLight(light, camera, LightNudge::Right);
  EXPECT_NEAR(moved.position.z, -0.5f, 1e-5f);
  EXPECT_NEAR(moved.position.x, 0.0f, 1e-5f);
}

TEST(LightNudgeTest, ADirectionalLightTurnsTowardsTheKeysDirectionAndKeepsItsLength) {
  Light light;
  light.type = LightType::Directional;
  light.direction = {0.0f, 0.0f, 2.0f};  // towards the camera
  const Camera camera = frontCamera();
  const Light right = nudgeLight(light, camera, LightNudge::Right);
  EXPECT_GT(right.direction.x, 0.1f);
  EXPECT_NEAR(glm::length(right.direction), 2.0f, 1e-5f);
  EXPECT_GT(nudgeLight(light, camera, LightNudge::Up).direction.y, 0.1f);
  EXPECT_LT(nudgeLight(light, camera, LightNudge::Down).direction.y, -0.1f);
  EXPECT_LT(nudgeLight(light, camera, LightNudge::Left).direction.x, -0.1f);
  EXPECT_EQ(nudgeLight(light, camera, LightNudge::Nearer).direction, light.direction) << "a direction has no distance";
}

TEST(LightNudgeTest, ACameraWithNoViewAxesLeavesTheLightAlone) {
  Camera camera = frontCamera();
  camera.up = {0.0f, 0.0f, 1.0f};  // parallel to the view direction
  Light light;
  EXPECT_EQ(nudgeLight(light, camera, LightNudge::Right).position, light.position);
}

TEST(CameraKeysTest, OrbitByDegreesTurnsTheEyeByThatAngleAtTheSameDistance) {
  const Camera camera = frontCamera();
  const Camera turned = camera_control::orbitByDegrees(camera, 90.0f, 0.0f);
  EXPECT_NEAR(glm::length(turned.eye - turned.target), 10.0f, 1e-4f);
  // 90° about up: the eye ends on the x axis (the object turned right: the eye went left).
  EXPECT_NEAR(std::abs(turned.eye.x), 10.0f, 1e-3f);
  EXPECT_NEAR(turned.eye.z, 0.0f, 1e-3f);
  const Camera tilted = camera_control::orbitByDegrees(camera, 0.0f, 5.0f);
  const float cosine = glm::dot(glm::normalize(tilted.eye), glm::normalize(camera.eye));
  EXPECT_NEAR(cosine, std::cos(glm::radians(5.0f)), 1e-4f);
}

}  // namespace
}  // namespace light_nudge_tests
}  // namespace lightlab

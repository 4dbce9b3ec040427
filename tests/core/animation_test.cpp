// --animate 'KEY=FROM..TO[:log]': the spec's text and each frame's value.

#include "lightlab/animation.hpp"

#include "lightlab/orbit.hpp"
#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

AnimatedParameter parsed(std::string_view text) {
  auto r = parseAnimateSpec(text);
  EXPECT_TRUE(std::holds_alternative<AnimatedParameter>(r)) << text;
  return std::holds_alternative<AnimatedParameter>(r) ? std::get<AnimatedParameter>(r) : AnimatedParameter{};
}

AnimateSpecError refused(std::string_view text) {
  auto r = parseAnimateSpec(text);
  EXPECT_TRUE(std::holds_alternative<AnimateSpecError>(r)) << text;
  return std::holds_alternative<AnimateSpecError>(r) ? std::get<AnimateSpecError>(r) : AnimateSpecError{};
}

TEST(AnimateSpec, ReadsKeyRangeAndSteps) {
  EXPECT_EQ(parsed("objects[0].material.shininess=1..1000:log"),
            (AnimatedParameter{"objects[0].material.shininess", 1.0, 1000.0, AnimationSteps::Logarithmic}));
  EXPECT_EQ(parsed("lights[0].attenuation[2]=0..0.5"),
            (AnimatedParameter{"lights[0].attenuation[2]", 0.0, 0.5, AnimationSteps::Linear}));
  EXPECT_EQ(parsed("camera.fovy_deg=60..-2.5e1"), (AnimatedParameter{"camera.fovy_deg", 60.0, -25.0}));
}

TEST(AnimateSpec, RefusesTextThatIsNotARange) {
  EXPECT_TRUE(refused("objects[0].material.shininess").keyPath.empty());
  EXPECT_EQ(refused("=1..2").keyPath, "");
  EXPECT_EQ(refused("a.b=1,2").keyPath, "a.b");
  EXPECT_EQ(refused("a.b=1..").keyPath, "a.b");
  EXPECT_EQ(refused("a.b=x..2").keyPath, "a.b");
  EXPECT_EQ(refused("a.b=1..2:lin").keyPath, "a.b");
  EXPECT_EQ(refused("a.b=1..inf").keyPath, "a.b");
  EXPECT_NE(refused("a.b=1..2..3").message.find("FROM..TO"), std::string::npos);
}

TEST(AnimateSpec, LogStepsNeedPositiveEnds) {
  const AnimateSpecError e = refused("objects[0].material.shininess=0..1000:log");
  EXPECT_EQ(e.keyPath, "objects[0].material.shininess");
  EXPECT_NE(e.message.find("greater than 0"), std::string::npos) << e.message;
  EXPECT_TRUE(e.badValue);
  EXPECT_FALSE(refused("a.b=x..2").badValue);
  refused("objects[0].material.shininess=-1..10:log");
  refused("objects[0].material.shininess=10..0:log");
}

TEST(AnimatedValue, EndFramesAreExactlyFromAndTo) {
  const AnimatedParameter lin{"k", 0.1, 0.7};
  const AnimatedParameter log{"k", 3.0, 7000.0, AnimationSteps::Logarithmic};
  for (int n : {2, 3, 7, 60}) {
    EXPECT_EQ(animatedValue(lin, 0, n), 0.1);
    EXPECT_EQ(animatedValue(lin, n - 1, n), 0.7);
    EXPECT_EQ(animatedValue(log, 0, n), 3.0);
    EXPECT_EQ(animatedValue(log, n - 1, n), 7000.0);
  }
  EXPECT_EQ(animatedValue(lin, 0, 1), 0.1);  // one frame: the start
}

TEST(AnimatedValue, LinearStepsAreEqualDifferences) {
  const AnimatedParameter p{"k", 0.0, 1.0};
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(animatedValue(p, i, 5), 0.25 * i);
  }
  const AnimatedParameter down{"k", 10.0, -10.0};
  EXPECT_DOUBLE_EQ(animatedValue(down, 2, 5), 0.0);
}

TEST(AnimatedValue, LogStepsAreEqualRatiosWithTheGeometricMeanInTheMiddle) {
  const AnimatedParameter p{"k", 1.0, 10000.0, AnimationSteps::Logarithmic};
  EXPECT_DOUBLE_EQ(animatedValue(p, 2, 5), 100.0);
  for (int i = 1; i < 5; ++i) {
    EXPECT_NEAR(animatedValue(p, i, 5) / animatedValue(p, i - 1, 5), 10.0, 1e-9);
  }
  const AnimatedParameter q{"k", 2.0, 800.0, AnimationSteps::Logarithmic};
  EXPECT_NEAR(animatedValue(q, 3, 7), std::sqrt(2.0 * 800.0), 1e-9);
}

TEST(OrbitSpec, ReadsLightKOrCamera) {
  EXPECT_EQ(parseOrbitSpec("camera"), (OrbitSpec{true, 0}));
  EXPECT_EQ(parseOrbitSpec("light:0"), (OrbitSpec{false, 0}));
  EXPECT_EQ(parseOrbitSpec("light:7"), (OrbitSpec{false, 7}));
  for (const char* bad : {"", "light", "light:", "light:-1", "light:1x", "sun", "Camera"}) {
    EXPECT_EQ(parseOrbitSpec(bad), std::nullopt) << bad;
  }
}

TEST(AnimationFrames, OverridesReadBackAsTheFramesScene) {
  Scene scene;
  scene.lights[0].position = glm::vec3(0.1f, 3.0f, 4.0f);
  AnimationPlan plan;
  plan.parameters.push_back({"objects[0].material.shininess", 1.0, 1000.0, AnimationSteps::Logarithmic});
  plan.orbits.push_back({false, 0});
  plan.orbits.push_back({true, 0});
  plan.frames = 7;
  const std::string json = sceneToJson(scene);
  for (int i = 0; i < plan.frames; ++i) {
    const std::vector<SceneOverride> overrides = animationFrameOverrides(plan, scene, glm::vec3(0.0f), i);
    ASSERT_EQ(overrides.size(), 3u);
    EXPECT_EQ(overrides[0].keyPath, "objects[0].material.shininess");
    EXPECT_EQ(overrides[1].keyPath, "lights[0].position");
    EXPECT_EQ(overrides[2].keyPath, "camera.eye");
    const SceneParseResult frame = parseScene(json, "frame", overrides);
    ASSERT_TRUE(frame.ok()) << frame.describe();
    EXPECT_EQ(frame.scene->objects[0].material.shininess,
              static_cast<float>(animatedValue(plan.parameters[0], i, plan.frames)));
    const glm::vec3 light =
        orbitAbout(scene.lights[0].position, glm::vec3(0.0f), glm::vec3(0, 1, 0), orbitAngle(i, plan.frames));
    EXPECT_EQ(frame.scene->lights[0].position, light) << i;  // exactly: the text reads back as the float
    const glm::vec3 eye =
        orbitAbout(scene.camera.eye, scene.camera.target, scene.camera.up, orbitAngle(i, plan.frames));
    EXPECT_EQ(frame.scene->camera.eye, eye) << i;
  }
  // Frame 0 is the scene as written but for the parameter's FROM.
  Scene first = scene;
  first.objects[0].material.shininess = 1.0f;
  EXPECT_EQ(*parseScene(json, "frame", animationFrameOverrides(plan, scene, glm::vec3(0.0f), 0)).scene, first);
}

TEST(AnimationFrames, ADirectionalLightTurnsItsDirection) {
  Scene scene;
  scene.lights[0].type = LightType::Directional;
  scene.lights[0].direction = glm::vec3(0.0f, 1.0f, 1.0f);
  AnimationPlan plan{{}, {{false, 0}}, 4};
  const std::vector<SceneOverride> o = animationFrameOverrides(plan, scene, glm::vec3(5.0f), 1);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].keyPath, "lights[0].direction");
  // A quarter turn of (0,1,1) about +y: (1,1,0), its height exactly kept
  // (cos(π/2) in float is −4.371139e-08, not 0).
  EXPECT_EQ(o[0].value, "[1,1,-4.371139e-08]");
}

TEST(AnimationFrames, AMissingLightIsReportedNotInvented) {
  Scene scene;  // one light
  AnimationPlan plan{{}, {{false, 0}, {false, 2}}, 4};
  EXPECT_EQ(orbitLightMissing(plan, scene), 2);
  EXPECT_EQ(animationFrameOverrides(plan, scene, glm::vec3(0.0f), 1).size(), 1u);
  plan.orbits.pop_back();
  EXPECT_EQ(orbitLightMissing(plan, scene), std::nullopt);
}

}  // namespace
}  // namespace lightlab

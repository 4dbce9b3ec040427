// --animate 'KEY=FROM..TO[:log]': the spec's text and each frame's value.

#include "lightlab/animation.hpp"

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

}  // namespace
}  // namespace lightlab

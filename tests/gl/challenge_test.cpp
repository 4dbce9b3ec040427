// Challenges against the renderer: for every built-in challenge, the score
// reaches "Matched!" when the hidden values are typed in and stays below it
// from the step's starting values (and from other values), with the target
// and the student's view drawn by the same renderer at the same size, as the
// viewer scores them (render/challenge_images).

#include "gl_test_environment.hpp"

#include "render/challenge_images.hpp"
#include "render/mesh_library.hpp"

#include "lightlab/builtin_challenges.hpp"
#include "lightlab/exponent_match.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace lightlab {
// Test names and failure messages name the challenge (found by ADL).
void PrintTo(const BuiltinChallenge& b, std::ostream* os) {
  *os << b.id;
}
}  // namespace lightlab

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::testing::challenge_tests {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 360;  // a half of a 640-wide view, as the viewer shows it

ChallengeScore scoreOf(const Scene& live, const Challenge& challenge, MeshLibrary& meshes) {
  std::string error;
  const auto images = renderChallenge(*sharedRenderer(), live, challenge, meshes, ".", kWidth, kHeight, &error);
  EXPECT_TRUE(images) << error;
  return images ? scoreChallenge(*images) : ChallengeScore{};
}

// `scene` with parameter `p` at `value`.
Scene withValue(const Scene& scene, const ChallengeParameter& p, glm::vec3 value) {
  const SceneParseResult r =
      parseScene(sceneToJson(scene), "test", {parameterOverride(p.keyPath, p.components, value)});
  EXPECT_TRUE(r.ok()) << r.describe();
  return r.ok() ? *r.scene : scene;
}

class BuiltinChallengeScore : public ::testing::TestWithParam<BuiltinChallenge> {};

TEST_P(BuiltinChallengeScore, TheHiddenValuesMatchAndTheStartDoesNot) {
  const LessonStep& step = GetParam().lesson.steps[0];
  const Challenge& challenge = *step.challenge;
  MeshLibrary meshes;
  const ChallengeScore start = scoreOf(step.scene, challenge, meshes);
  EXPECT_FALSE(start.matched()) << "from the start: " << start.shareWithin;
  EXPECT_LT(start.shareWithin, start.bestShare);

  // The hidden values typed in, one parameter after the other.
  Scene typed = step.scene;
  for (const ChallengeParameter& p : challenge.parameters) {
    typed = withValue(typed, p, p.hidden);
  }
  const ChallengeScore answer = scoreOf(typed, challenge, meshes);
  EXPECT_TRUE(answer.matched()) << answer.shareWithin << " of " << answer.bestShare;
  if (challenge.targetSet.empty()) {
    EXPECT_EQ(answer.shareWithin, 1.0);
    EXPECT_EQ(answer.meanDifference, 0.0);
  }

  // Each parameter a little off (10 % of its range in every component): not matched.
  for (const ChallengeParameter& p : challenge.parameters) {
    SCOPED_TRACE(p.keyPath);
    const float nudge = 0.1f * (p.max - p.min);
    glm::vec3 off = p.hidden;
    for (int c = 0; c < p.components; ++c) {
      off[c] = p.hidden[c] + nudge <= p.max ? p.hidden[c] + nudge : p.hidden[c] - nudge;
    }
    const ChallengeScore near = scoreOf(withValue(typed, p, off), challenge, meshes);
    EXPECT_FALSE(near.matched()) << near.shareWithin << " of " << near.bestShare;
    EXPECT_GT(near.meanDifference, answer.meanDifference);
  }
}

INSTANTIATE_TEST_SUITE_P(Challenges, BuiltinChallengeScore, ::testing::ValuesIn(builtinChallenges()),
                         [](const ::testing::TestParamInfo<BuiltinChallenge>& param) {
                           std::string name;
                           for (const char c : param.param.id) {
                             name += c == '-' ? '_' : c;
                           }
                           return name;
                         });

// The Blinn-Phong exponent challenge's answer, e'(32), is the best exponent
// to within the slider's steps: halving or doubling it scores lower, and so
// does Phong's own α (the larger Blinn-Phong highlight).
TEST(ChallengeScore, TheMatchedExponentIsTheBestBlinnPhongAnswerToAPhongHighlight) {
  const auto lesson = findBuiltinChallenge("challenge-blinn-phong-exponent");
  ASSERT_TRUE(lesson);
  const LessonStep& step = lesson->steps[0];
  const ChallengeParameter& e = step.challenge->parameters[0];
  MeshLibrary meshes;
  const auto at = [&](double exponent) {
    return scoreOf(withValue(step.scene, e, glm::vec3(static_cast<float>(exponent))), *step.challenge, meshes);
  };
  const double matched = matchedBlinnPhongExponent(32.0);
  const ChallengeScore best = at(matched);
  EXPECT_TRUE(best.matched());
  EXPECT_GT(best.shareWithin, 0.9);  // Blinn-Phong at e' is close to Phong at α
  for (const double other : {32.0, matched / 2.0, matched * 2.0}) {
    const ChallengeScore s = at(other);
    EXPECT_LT(s.shareWithin, best.shareWithin) << "e = " << other;
    EXPECT_GT(s.meanDifference, best.meanDifference) << "e = " << other;
  }
}

}  // namespace
}  // namespace lightlab::testing::challenge_tests

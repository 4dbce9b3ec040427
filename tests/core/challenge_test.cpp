#include "lightlab/challenge.hpp"
#include "lightlab/builtin_challenges.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/exponent_match.hpp"
#include "lightlab/lesson.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::challenge_tests {
namespace {

std::vector<std::string> keyPaths(const LessonParseResult& r) {
  std::vector<std::string> paths;
  for (const SceneError& e : r.errors) {
    paths.push_back(e.keyPath);
  }
  return paths;
}

// A lesson of one step: `step` is the step's JSON object.
LessonParseResult parseStep(const std::string& step) {
  return parseLesson(R"({"title": "T", "steps": [)" + step + "]}", "lesson.json", {});
}

// A challenge step on the default scene with `parameters` (the JSON array's contents).
LessonParseResult parseChallenge(const std::string& parameters, const std::string& extra = "") {
  return parseStep(R"({"kind": "challenge", "title": "C", "scene": "builtin:default", "challenge": {"parameters": [)" +
                   parameters + "]" + extra + "}}");
}

bool mentions(const LessonParseResult& r, const std::string& text) {
  return r.describe().find(text) != std::string::npos;
}

TEST(Challenge, AStepCarriesItsParametersHiddenValuesAndRanges) {
  const auto r = parseChallenge(
      R"({"path": "objects[0].material.shininess", "label": "α", "hidden": 90, "range": [1, 500], "log": true},
         {"path": "lights[0].position", "hidden": [-2, 1, 3], "range": [-5, 5]})");
  ASSERT_TRUE(r.ok()) << r.describe();
  const LessonStep& s = r.lesson->steps[0];
  EXPECT_EQ(s.kind, "challenge");
  ASSERT_TRUE(s.challenge);
  ASSERT_EQ(s.challenge->parameters.size(), 2u);
  const ChallengeParameter& alpha = s.challenge->parameters[0];
  EXPECT_EQ(alpha.keyPath, "objects[0].material.shininess");
  EXPECT_EQ(alpha.label, "α");
  EXPECT_EQ(alpha.components, 1);
  EXPECT_EQ(alpha.hidden.x, 90.0f);
  EXPECT_EQ(alpha.min, 1.0f);
  EXPECT_EQ(alpha.max, 500.0f);
  EXPECT_TRUE(alpha.logarithmic);
  const ChallengeParameter& position = s.challenge->parameters[1];
  EXPECT_EQ(position.label, "lights[0].position");  // no label: the key path
  EXPECT_EQ(position.components, 3);
  EXPECT_EQ(position.hidden, glm::vec3(-2.0f, 1.0f, 3.0f));
  EXPECT_FALSE(position.logarithmic);
  // The student starts from the scene as it is; the hidden values are only in the target.
  EXPECT_EQ(s.scene, defaultScene());
}

TEST(Challenge, ARangeDefaultsToTheParametersTable) {
  const auto r = parseChallenge(R"({"path": "lights[0].attenuation", "hidden": [1, 0.5, 0.25]},
                                  {"path": "objects[0].material.shininess", "hidden": 64})");
  ASSERT_TRUE(r.ok()) << r.describe();
  const ChallengeParameter& abc = r.lesson->steps[0].challenge->parameters[0];
  EXPECT_EQ(abc.min, parameters::kAttenuation.min);
  EXPECT_EQ(abc.max, parameters::kAttenuation.max);
  const ChallengeParameter& alpha = r.lesson->steps[0].challenge->parameters[1];
  EXPECT_EQ(alpha.max, parameters::kShininess.max);
  EXPECT_TRUE(alpha.logarithmic);
}

TEST(Challenge, AnUnknownKeyPathIsAnErrorAtItsPath) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shinines", "hidden": 90, "range": [1, 500]},
                                  {"path": "lights[3].position", "hidden": [0, 0, 0], "range": [-5, 5]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), (std::vector<std::string>{"steps[0].challenge.parameters[0].path",
                                                   "steps[0].challenge.parameters[1].path"}))
      << r.describe();
  EXPECT_TRUE(mentions(r, "\"objects[0].material.shinines\" names nothing in the step's scene")) << r.describe();
}

TEST(Challenge, AParameterThatIsNotANumberOrAVectorIsAnError) {
  const auto r = parseChallenge(R"({"path": "lighting.model", "hidden": 1, "range": [0, 1]},
                                  {"path": "objects[0].material", "hidden": 1, "range": [0, 1]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), (std::vector<std::string>{"steps[0].challenge.parameters[0].path",
                                                   "steps[0].challenge.parameters[1].path"}))
      << r.describe();
  EXPECT_TRUE(mentions(r, "is a string (\"phong\"), not a number or a vector of 3 numbers")) << r.describe();
  EXPECT_TRUE(mentions(r, "is object, not a number")) << r.describe();
}

TEST(Challenge, AHiddenValueOutOfItsRangeIsAnError) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 900, "range": [1, 500]},
                                  {"path": "lights[0].position", "hidden": [0, 9, 3], "range": [-5, 5]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), (std::vector<std::string>{"steps[0].challenge.parameters[0].hidden",
                                                   "steps[0].challenge.parameters[1].hidden[1]"}))
      << r.describe();
  EXPECT_TRUE(mentions(r, "expected a value in the slider's range [1, 500], got 900")) << r.describe();
}

TEST(Challenge, AHiddenValueOfTheWrongShapeIsAnError) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": [1, 2, 3], "range": [1, 500]},
                                  {"path": "lights[0].position", "hidden": 2, "range": [-5, 5]},
                                  {"path": "objects[0].material.ks", "hidden": "red"})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), (std::vector<std::string>{"steps[0].challenge.parameters[0].hidden",
                                                   "steps[0].challenge.parameters[1].hidden",
                                                   "steps[0].challenge.parameters[2].hidden"}))
      << r.describe();
  EXPECT_TRUE(mentions(r, "a number, as objects[0].material.shininess is a number")) << r.describe();
  EXPECT_TRUE(mentions(r, "3 numbers, as lights[0].position is a vector")) << r.describe();
}

TEST(Challenge, AHiddenValueTheSceneRulesRefuseIsAnError) {
  // Attenuation may not be all zero (the light would be infinitely bright).
  const auto r = parseChallenge(R"({"path": "lights[0].attenuation", "hidden": [0, 0, 0]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), std::vector<std::string>{"steps[0].challenge.parameters[0].hidden"}) << r.describe();
  EXPECT_TRUE(mentions(r, "not a valid value for lights[0].attenuation")) << r.describe();
}

TEST(Challenge, AHiddenValueEqualToTheScenesOwnIsAnError) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 32})");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(mentions(r, "differs from the scene's own")) << r.describe();
}

TEST(Challenge, APositionNeedsARangeAndARangeMustBeOrdered) {
  const auto r = parseChallenge(R"({"path": "lights[0].position", "hidden": [1, 2, 3]},
                                  {"path": "objects[0].material.shininess", "hidden": 64, "range": [500, 1]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), (std::vector<std::string>{"steps[0].challenge.parameters[0].range",
                                                   "steps[0].challenge.parameters[1].range"}))
      << r.describe();
  EXPECT_TRUE(mentions(r, "no default range for \"lights[0].position\"")) << r.describe();
}

TEST(Challenge, TheChallengeBelongsToAChallengeStepOnly) {
  const auto missing = parseStep(R"({"kind": "challenge", "title": "C", "scene": "builtin:default"})");
  EXPECT_EQ(keyPaths(missing), std::vector<std::string>{"steps[0].challenge"}) << missing.describe();
  const auto stray = parseStep(R"({"title": "S", "scene": "builtin:default",
      "challenge": {"parameters": [{"path": "objects[0].material.shininess", "hidden": 64}]}})");
  EXPECT_EQ(keyPaths(stray), std::vector<std::string>{"steps[0].challenge"}) << stray.describe();
  const auto empty = parseChallenge("");
  EXPECT_EQ(keyPaths(empty), std::vector<std::string>{"steps[0].challenge.parameters"}) << empty.describe();
  const auto unknown =
      parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 64, "answer": 3})", R"(, "hint": "x")");
  EXPECT_EQ(keyPaths(unknown),
            (std::vector<std::string>{"steps[0].challenge.hint", "steps[0].challenge.parameters[0].answer"}))
      << unknown.describe();
  const auto twice = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 64},
                                      {"path": "objects[0].material.shininess", "hidden": 65})");
  EXPECT_EQ(keyPaths(twice), std::vector<std::string>{"steps[0].challenge.parameters[1].path"}) << twice.describe();
}

TEST(Challenge, ATargetSetIsCheckedByTheSceneRules) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 64})",
                                R"(, "target_set": ["lighting.model=\"toon\""])");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), std::vector<std::string>{"steps[0].challenge.target_set"}) << r.describe();
  EXPECT_TRUE(mentions(r, "the target is not a valid scene: lighting.model")) << r.describe();
}

TEST(Challenge, TheTargetHasTheHiddenValuesThenTheTargetSet) {
  const auto r = parseChallenge(R"({"path": "objects[0].material.shininess", "hidden": 64},
                                  {"path": "lights[0].position", "hidden": [-2, 1, 3], "range": [-5, 5]})",
                                R"(, "target_set": ["lighting.model=\"blinn-phong\""])");
  ASSERT_TRUE(r.ok()) << r.describe();
  const LessonStep& s = r.lesson->steps[0];
  const SceneParseResult target = challengeTarget(s.scene, *s.challenge);
  ASSERT_TRUE(target.ok()) << target.describe();
  EXPECT_EQ(target.scene->objects[0].material.shininess, 64.0f);
  EXPECT_EQ(target.scene->lights[0].position, glm::vec3(-2.0f, 1.0f, 3.0f));
  EXPECT_EQ(target.scene->lighting.model, LightingModel::BlinnPhong);
  const SceneParseResult answer = challengeAnswer(s.scene, *s.challenge);
  ASSERT_TRUE(answer.ok());
  EXPECT_EQ(answer.scene->objects[0].material.shininess, 64.0f);
  EXPECT_EQ(answer.scene->lighting.model, LightingModel::Phong);  // the target_set is the target's only
  // The target follows the student's scene in what the challenge does not hide (the camera).
  Scene moved = s.scene;
  moved.camera.eye = {1.0f, 2.0f, 9.0f};
  EXPECT_EQ(challengeTarget(moved, *s.challenge).scene->camera.eye, moved.camera.eye);
}

TEST(Challenge, ReadParameterReadsNumbersAndVectors) {
  const Scene s = defaultScene();
  const auto alpha = readParameter(s, "objects[0].material.shininess");
  ASSERT_TRUE(alpha);
  EXPECT_EQ(alpha->components, 1);
  EXPECT_EQ(alpha->value.x, s.objects[0].material.shininess);
  const auto eye = readParameter(s, "camera.eye");
  ASSERT_TRUE(eye);
  EXPECT_EQ(eye->components, 3);
  EXPECT_EQ(eye->value, s.camera.eye);
  EXPECT_FALSE(readParameter(s, "objects[1].material.shininess"));
  EXPECT_FALSE(readParameter(s, "objects[0]."));
  EXPECT_FALSE(readParameter(s, "lighting.model"));
}

TEST(Challenge, ALessonWithChallengeAndExerciseStepsReadsBackAsWritten) {
  const auto r = parseLesson(R"({"title": "T", "steps": [
    {"kind": "challenge", "title": "C", "scene": "builtin:default", "set": ["lighting.model=\"blinn-phong\""],
     "challenge": {"parameters": [{"path": "objects[0].material.shininess", "label": "e", "hidden": 128.5, "range": [1, 1000], "log": false},
                                  {"path": "lights[0].attenuation", "hidden": [1, 0.25, 0.5]}],
                   "target_set": ["lighting.model=\"phong\"", "objects[0].material.shininess=32"]}},
    {"kind": "exercise", "title": "E", "exercise": "builtin:exercise-phong-specular"}]})",
                             "lesson.json", {});
  ASSERT_TRUE(r.ok()) << r.describe();
  const std::string text = lessonToJson(*r.lesson);
  const auto again = parseLesson(text, "again.json", {});
  ASSERT_TRUE(again.ok()) << again.describe() << "\n" << text;
  EXPECT_EQ(*again.lesson, *r.lesson) << text;
  EXPECT_FALSE(again.lesson->steps[0].challenge->parameters[0].logarithmic);
}

TEST(Exercise, AnExerciseStepNamesItsExercise) {
  const auto r = parseStep(R"({"kind": "exercise", "title": "E", "exercise": "exercises/my-specular.json"})");
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.lesson->steps[0].exerciseRef, "exercises/my-specular.json");
  EXPECT_EQ(r.lesson->steps[0].scene, defaultScene());  // no scene: the default one
  EXPECT_FALSE(r.lesson->steps[0].challenge);
}

TEST(Exercise, TheExerciseMustBeANonEmptyStringInAnExerciseStep) {
  EXPECT_EQ(keyPaths(parseStep(R"({"kind": "exercise", "title": "E"})")),
            std::vector<std::string>{"steps[0].exercise"});
  EXPECT_EQ(keyPaths(parseStep(R"({"kind": "exercise", "title": "E", "exercise": 3})")),
            std::vector<std::string>{"steps[0].exercise"});
  EXPECT_EQ(keyPaths(parseStep(R"({"kind": "exercise", "title": "E", "exercise": ""})")),
            std::vector<std::string>{"steps[0].exercise"});
  EXPECT_EQ(keyPaths(parseStep(R"({"title": "E", "scene": "builtin:default", "exercise": "builtin:exercise-x"})")),
            std::vector<std::string>{"steps[0].exercise"});
  const auto kind = parseStep(R"({"kind": "quiz", "title": "Q", "scene": "builtin:default"})");
  EXPECT_EQ(keyPaths(kind), std::vector<std::string>{"steps[0].kind"});
  EXPECT_TRUE(mentions(kind, R"(expected one of "scene", "challenge", "exercise", got "quiz")")) << kind.describe();
}

TEST(BuiltinChallenges, AtLeastFourEachOneStepWhoseHiddenValuesDifferFromTheStart) {
  const auto& all = builtinChallenges();
  ASSERT_GE(all.size(), 4u);
  for (const BuiltinChallenge& b : all) {
    SCOPED_TRACE(std::string(b.id));
    ASSERT_EQ(b.lesson.steps.size(), 1u);
    const LessonStep& s = b.lesson.steps[0];
    EXPECT_EQ(s.kind, "challenge");
    ASSERT_TRUE(s.challenge);
    ASSERT_FALSE(s.challenge->parameters.empty());
    for (const ChallengeParameter& p : s.challenge->parameters) {
      const auto start = readParameter(s.scene, p.keyPath);
      ASSERT_TRUE(start);
      EXPECT_NE(start->value, p.hidden);
    }
    EXPECT_TRUE(challengeTarget(s.scene, *s.challenge).ok());
    // Opened by name like a built-in lesson (the viewer, the web page's #open=).
    const auto opened = findBuiltinLesson(b.id);
    ASSERT_TRUE(opened);
    EXPECT_EQ(*opened, b.lesson);
  }
  EXPECT_FALSE(findBuiltinChallenge("challenge-nope"));
}

TEST(BuiltinChallenges, TheBlinnPhongExponentsAnswerIsTheMatchedExponent) {
  const auto lesson = findBuiltinChallenge("challenge-blinn-phong-exponent");
  ASSERT_TRUE(lesson);
  const LessonStep& s = lesson->steps[0];
  ASSERT_EQ(s.challenge->parameters.size(), 1u);
  EXPECT_EQ(s.scene.lighting.model, LightingModel::BlinnPhong);
  // e'(32) = 128.697, to the slider's tenths.
  EXPECT_NEAR(s.challenge->parameters[0].hidden.x, matchedBlinnPhongExponent(32.0), 0.05);
  EXPECT_EQ(s.challenge->parameters[0].hidden.x, 128.7f);
  const SceneParseResult target = challengeTarget(s.scene, *s.challenge);
  ASSERT_TRUE(target.ok());
  EXPECT_EQ(target.scene->lighting.model, LightingModel::Phong);
  EXPECT_EQ(target.scene->objects[0].material.shininess, 32.0f);
}

}  // namespace
}  // namespace lightlab::challenge_tests

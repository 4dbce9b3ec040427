#include "lightlab/lesson.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <filesystem>
#include <fstream>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// Every error's "keyPath: message", for asserting where a problem was found.
std::vector<std::string> keyPaths(const LessonParseResult& r) {
  std::vector<std::string> paths;
  for (const SceneError& e : r.errors) {
    paths.push_back(e.keyPath);
  }
  return paths;
}

LessonParseResult parse(std::string_view text, const fs::path& folder = {}) {
  return parseLesson(text, "lesson.json", folder);
}

TEST(Lesson, AStepNamesABuiltinSceneWithOverrides) {
  const auto r = parse(R"({"title": "T", "steps": [
    {"title": "One", "notes": "n", "scene": "builtin:default", "set": ["objects[0].material.shininess=128"]}]})");
  ASSERT_TRUE(r.ok()) << r.describe();
  ASSERT_EQ(r.lesson->steps.size(), 1u);
  const LessonStep& s = r.lesson->steps[0];
  EXPECT_EQ(s.title, "One");
  EXPECT_EQ(s.notes, "n");
  EXPECT_EQ(s.sceneRef, "builtin:default");
  Scene expected = defaultScene();
  expected.objects[0].material.shininess = 128.0f;
  EXPECT_EQ(s.scene, expected);
  EXPECT_EQ(s.tools, LessonTools{});
}

TEST(Lesson, AnInlineScenesErrorsKeepTheirKeyPathsUnderTheStep) {
  const auto r = parse(R"({"steps": [
    {"title": "A", "scene": "builtin:default"},
    {"title": "B", "scene": "builtin:default"},
    {"title": "C", "scene": {"lights": [{"position": [0, 1]}]}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(keyPaths(r), std::vector<std::string>{"steps[2].scene.lights[0].position"}) << r.describe();
  EXPECT_NE(r.describe().find("lesson.json: steps[2].scene.lights[0].position: expected"), std::string::npos)
      << r.describe();
}

TEST(Lesson, EveryProblemIsReportedWithItsKeyPath) {
  const auto r = parse(R"({"steps": [
    {"scene": "builtin:nope", "colour": 1},
    {"title": "B", "scene": "builtin:default", "set": ["no equals sign", "objects[0].material.shininess=-5"]},
    {"title": "C", "scene": 3, "tools": {"open": ["probe", "teapot"], "split": "sideways", "probe_light": 4,
                                          "probe": {"object": 2, "point": [0, 0]}, "zoom": true}},
    {"title": "D", "kind": "quiz", "scene": "builtin:default", "tools": {"split": "models", "difference": true}}]})");
  ASSERT_FALSE(r.ok());
  const std::vector<std::string> expected = {
      "steps[0].colour",
      "steps[0].title",
      "steps[0].scene",
      "steps[1].set[0]",
      "steps[1].scene.objects[0].material.shininess",
      "steps[2].scene",
      "steps[2].tools.zoom",
      "steps[2].tools.open[1]",
      "steps[2].tools.split",
      "steps[2].tools.probe.object",
      "steps[2].tools.probe.point",
      "steps[2].tools.probe_light",
      "steps[3].kind",
      "steps[3].tools.difference",
  };
  EXPECT_EQ(keyPaths(r), expected) << r.describe();
}

TEST(Lesson, ALessonNeedsSteps) {
  EXPECT_EQ(keyPaths(parse(R"({"steps": []})")), std::vector<std::string>{"steps"});
  EXPECT_EQ(keyPaths(parse(R"({"title": "no steps"})")), std::vector<std::string>{"steps"});
  EXPECT_EQ(keyPaths(parse(R"([1, 2])")), std::vector<std::string>{""});
  const auto syntax = parse("{\"steps\": [\n  {\"title\": }]}");
  ASSERT_EQ(syntax.errors.size(), 1u);
  EXPECT_NE(syntax.errors[0].message.find("line 2"), std::string::npos) << syntax.describe();
}

TEST(Lesson, SceneFilesAreReadBesideTheLessonAndTheirErrorsNameTheFile) {
  const fs::path folder = fs::temp_directory_path() / "lightlab-lesson-test";
  fs::create_directories(folder);
  std::ofstream(folder / "good.json") << R"({"objects": [{"mesh": "torus"}]})";
  std::ofstream(folder / "bad.json") << R"({"objects": [{"mesh": "teapot"}]})";
  const auto r = parse(R"({"steps": [{"title": "A", "scene": "good.json", "set": ["background=0.5"]},
                                     {"title": "B", "scene": "bad.json"},
                                     {"title": "C", "scene": "missing.json"}]})",
                       folder);
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(keyPaths(r), (std::vector<std::string>{"steps[1].scene", "steps[2].scene"})) << r.describe();
  EXPECT_NE(r.errors[0].message.find("bad.json: objects[0].mesh"), std::string::npos) << r.describe();
  EXPECT_NE(r.errors[1].message.find("missing.json"), std::string::npos) << r.describe();

  const auto ok = parse(R"({"steps": [{"title": "A", "scene": "good.json", "set": ["background=0.5"]}]})", folder);
  ASSERT_TRUE(ok.ok()) << ok.describe();
  EXPECT_EQ(std::get<BuiltinMesh>(ok.lesson->steps[0].scene.objects[0].mesh), BuiltinMesh::Torus);
  EXPECT_EQ(ok.lesson->steps[0].scene.background, glm::vec3(0.5f));
  fs::remove_all(folder);
}

TEST(Lesson, ToolsReadAsWritten) {
  const auto r = parse(R"({"steps": [{"title": "A", "scene": "builtin:default", "tools": {
      "open": ["explorer", "compare", "code"], "split": "shading", "matched": false, "divider": 0.3,
      "probe": {"object": 0, "point": [0.1, 0.2, 0.9]}, "probe_light": 0, "normal_matrix": "model",
      "vertex_normals": true, "face_normals": true, "terms": "attenuation", "term_light": 0}}]})");
  ASSERT_TRUE(r.ok()) << r.describe();
  const LessonTools& t = r.lesson->steps[0].tools;
  EXPECT_TRUE(t.explorer && t.compare && t.code && !t.probe && !t.normals);
  EXPECT_EQ(t.split, LessonSplit::Shading);
  EXPECT_FALSE(t.matched);
  EXPECT_FLOAT_EQ(t.divider, 0.3f);
  ASSERT_TRUE(t.probePoint);
  EXPECT_EQ(t.probePoint->point, glm::vec3(0.1f, 0.2f, 0.9f));
  EXPECT_EQ(t.normalMatrix, NormalTransformMode::ModelMatrix);
  EXPECT_TRUE(t.vertexNormals && t.faceNormals);
  EXPECT_EQ(t.terms, LessonTerms::Attenuation);
}

TEST(Lesson, WritesAndReadsBackTheSame) {
  Lesson lesson = *findBuiltinLesson("lesson-lighting");
  // An inline step, as "Add the current state as a step" makes.
  LessonStep added;
  added.title = "Added";
  added.scene = findBuiltinScene("two-lights-torus").value();
  added.tools.probe = true;
  added.tools.code = true;
  added.tools.probePoint = LessonTools::ProbePoint{0, {0.3f, 0.7f, 0.1f}};
  added.tools.divider = 0.2f;
  lesson.steps.push_back(added);
  const std::string text = lessonToJson(lesson);
  const auto back = parse(text);
  ASSERT_TRUE(back.ok()) << back.describe() << "\n" << text;
  EXPECT_EQ(*back.lesson, lesson);
  EXPECT_NE(text.find("\"scene\": \"builtin:slides-point-lighted-cube\""), std::string::npos);
  EXPECT_NE(text.find("\"divider\": 0.2,"), std::string::npos) << text;  // not 0.20000000298023224
  // Compact, for links: one line, the same lesson.
  const std::string compact = lessonToJson(lesson, JsonLayout::Compact);
  EXPECT_EQ(compact.find('\n'), std::string::npos);
  EXPECT_LT(compact.size(), text.size() * 3 / 4);
  const auto fromLink = parse(compact);
  ASSERT_TRUE(fromLink.ok()) << fromLink.describe();
  EXPECT_EQ(*fromLink.lesson, lesson);
}

TEST(Lesson, LessonsAreToldFromScenes) {
  EXPECT_TRUE(looksLikeLesson(R"({"steps": []})"));
  EXPECT_FALSE(looksLikeLesson(R"({"objects": []})"));
  EXPECT_FALSE(looksLikeLesson(R"({"steps": 3})"));
  EXPECT_FALSE(looksLikeLesson("not json"));
  EXPECT_FALSE(looksLikeLesson(sceneToJson(defaultScene())));
}

TEST(Lesson, StepSlugs) {
  EXPECT_EQ(stepSlug(2, 9, "The halfway vector"), "03-the-halfway-vector");
  EXPECT_EQ(stepSlug(0, 120, "α from 1 to 1000"), "001-from-1-to-1000");
  EXPECT_EQ(stepSlug(9, 10, "Normals transformed with (M⁻¹)ᵀ"), "10-normals-transformed-with-m");
  EXPECT_EQ(stepSlug(0, 1, "αβ"), "01-step");
}

TEST(BuiltinLesson, FollowsTheLectureWithItsNumbers) {
  const auto lesson = findBuiltinLesson("lesson-lighting");
  ASSERT_TRUE(lesson);
  ASSERT_GE(lesson->steps.size(), 8u);
  const auto& steps = lesson->steps;
  EXPECT_EQ(steps[0].scene, findBuiltinScene("slides-point-lighted-cube").value());
  // The normal matrix: M against (M⁻¹)ᵀ on the same non-uniformly scaled cube.
  EXPECT_EQ(steps[1].scene, steps[2].scene);
  EXPECT_EQ(steps[1].tools.normalMatrix, NormalTransformMode::ModelMatrix);
  EXPECT_EQ(steps[2].tools.normalMatrix, NormalTransformMode::InverseTranspose);
  EXPECT_EQ(steps[1].scene.objects[0].transforms.size(), 2u);
  {
    // A scale after a rotation: M really bends a face normal off (M⁻¹)ᵀ's.
    const glm::mat4 m = steps[1].scene.objects[0].modelMatrix();
    const auto wrong = normalTransformFor(NormalTransformMode::ModelMatrix, m);
    const auto right = normalTransformFor(NormalTransformMode::InverseTranspose, m);
    ASSERT_TRUE(wrong && right);
    const glm::vec3 face(1.0f, 0.0f, 0.0f);
    const float cosine = glm::dot(glm::normalize(wrong->linear * face), glm::normalize(right->linear * face));
    EXPECT_LT(cosine, 0.95f) << "the normal-matrix steps would look the same";
  }
  // Point against directional light.
  EXPECT_EQ(steps[3].scene.lights[0].type, LightType::Point);
  EXPECT_EQ(steps[4].scene.lights[0].type, LightType::Directional);
  // α from 1 to 1000, attenuation, the halfway vector, the matched exponent.
  EXPECT_EQ(steps[6].scene.objects.size(), std::size(kShininessSweep));
  EXPECT_EQ(steps[7].scene.lights[0].attenuation, glm::vec3(1.0f, 0.35f, 0.44f));
  EXPECT_EQ(steps[8].scene.lighting.model, LightingModel::BlinnPhong);
  EXPECT_EQ(steps.back().tools.split, LessonSplit::Models);
  EXPECT_TRUE(steps.back().tools.matched);
  for (const LessonStep& s : steps) {
    EXPECT_FALSE(s.title.empty());
    EXPECT_FALSE(s.notes.empty()) << s.title;
  }
}

}  // namespace
}  // namespace lightlab

#include "lightlab/scene_description.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace lightlab {
namespace {

constexpr float kWide = 16.0f / 9.0f;

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) {
    ++count;
  }
  return count;
}

Scene defaultWithShininess(float alpha) {
  Scene s = defaultScene();
  s.objects[0].material.shininess = alpha;
  return s;
}

// The issue's own example is what the default scene says: a blue sphere
// under the light at (3, 4, 5), which is up and to the right of the eye at
// (0, 1.5, 6), so the highlight sits up and to the right on the sphere.
TEST(SceneDescription, DefaultSceneReadsAsTheIssueExample) {
  const SceneDescription d = describeScene(defaultScene(), kWide);
  EXPECT_EQ(d.name, "LightLab view");
  EXPECT_EQ(d.text,
            "Blue sphere, Phong, α 32: a small, bright highlight up and to the right of centre; light 1 at (3, 4, 5)");
  ASSERT_EQ(d.objects.size(), 1u);
  EXPECT_EQ(d.objects[0].colour, "blue");
  EXPECT_EQ(d.objects[0].shape, "sphere");
  EXPECT_GT(d.objects[0].visibleSamples, 0u);
  ASSERT_TRUE(d.objects[0].highlight.has_value());
  EXPECT_EQ(d.objects[0].highlight->direction, ScreenDirection::UpRight);
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EQ(d.lights[0].text, "light 1 at (3, 4, 5)");
}

TEST(SceneDescription, NameStaysTheSameWhenTheSceneChanges) {
  EXPECT_EQ(describeScene(findBuiltinScene("two-lights-torus").value(), kWide).name, "LightLab view");
  EXPECT_EQ(describeScene(Scene{}, 1.0f).name, "LightLab view");
}

TEST(SceneDescription, HighlightMovesLeftWithTheLight) {
  Scene s = defaultScene();
  s.lights[0].position = {-3.0f, 4.0f, 5.0f};
  const SceneDescription upLeft = describeScene(s, kWide);
  ASSERT_TRUE(upLeft.objects[0].highlight.has_value());
  EXPECT_EQ(upLeft.objects[0].highlight->direction, ScreenDirection::UpLeft);
  EXPECT_NE(upLeft.text.find("up and to the left of centre"), std::string::npos) << upLeft.text;
  EXPECT_EQ(upLeft.text.find("to the right"), std::string::npos) << upLeft.text;

  // At the eye's height, far to the left: the highlight is left of centre.
  s.lights[0].position = {-8.0f, 1.5f, 6.0f};
  const SceneDescription left = describeScene(s, kWide);
  ASSERT_TRUE(left.objects[0].highlight.has_value());
  EXPECT_EQ(left.objects[0].highlight->direction, ScreenDirection::Left);
  EXPECT_NE(left.text.find("highlight left of centre"), std::string::npos) << left.text;
}

TEST(SceneDescription, HighlightBelowAndAtTheCentre) {
  Scene s = defaultScene();
  s.lights[0].position = {0.0f, -6.0f, 4.0f};
  const SceneDescription below = describeScene(s, kWide);
  ASSERT_TRUE(below.objects[0].highlight.has_value());
  EXPECT_EQ(below.objects[0].highlight->direction, ScreenDirection::Down);
  // A light at the eye puts the mirror direction straight back at the eye
  // from the point facing it: the centre of the disc.
  s.lights[0].position = s.camera.eye;
  const SceneDescription centre = describeScene(s, kWide);
  ASSERT_TRUE(centre.objects[0].highlight.has_value());
  EXPECT_EQ(centre.objects[0].highlight->direction, ScreenDirection::Centre);
  EXPECT_NE(centre.text.find("highlight at the centre"), std::string::npos) << centre.text;
}

// The light on the far side of the sphere, on the line through the eye and
// the centre: no point the eye sees has n·l > 0, so no highlight (and no
// diffuse light either).
TEST(SceneDescription, NoHighlightWhenLightIsBehindTheObject) {
  Scene s = defaultScene();
  s.lights[0].position = -2.0f * s.camera.eye;
  const SceneDescription point = describeScene(s, kWide);
  EXPECT_FALSE(point.objects[0].highlight.has_value());
  EXPECT_FALSE(point.objects[0].diffuseLit);
  EXPECT_NE(point.text.find("no visible highlight"), std::string::npos) << point.text;
  EXPECT_EQ(point.text.find("a small"), std::string::npos) << point.text;

  s.lights[0].type = LightType::Directional;
  s.lights[0].direction = -s.camera.eye;
  const SceneDescription directional = describeScene(s, kWide);
  EXPECT_FALSE(directional.objects[0].highlight.has_value());
  EXPECT_NE(directional.text.find("no visible highlight"), std::string::npos) << directional.text;
}

TEST(SceneDescription, NoHighlightWithoutSpecularReflection) {
  Scene s = defaultScene();
  s.objects[0].material.ks = glm::vec3(0.0f);
  const SceneDescription d = describeScene(s, kWide);
  EXPECT_FALSE(d.objects[0].highlight.has_value());
  EXPECT_TRUE(d.objects[0].diffuseLit);
  EXPECT_EQ(d.text, "Blue sphere, Phong, α 32: no visible highlight; light 1 at (3, 4, 5)");
}

// On a sphere facing the viewer the half-peak area is (1 − 0.5^(1/α))/2 of
// the disc: 0.042 at α 8, 0.0014 at α 256 (the header's thresholds).
TEST(SceneDescription, LowShininessIsLargeHighShininessIsSmall) {
  const SceneDescription broad = describeScene(defaultWithShininess(8.0f), kWide);
  const SceneDescription sharp = describeScene(defaultWithShininess(256.0f), kWide);
  ASSERT_TRUE(broad.objects[0].highlight.has_value());
  ASSERT_TRUE(sharp.objects[0].highlight.has_value());
  EXPECT_EQ(broad.objects[0].highlight->size, HighlightSize::Large);
  EXPECT_EQ(sharp.objects[0].highlight->size, HighlightSize::Small);
  EXPECT_NEAR(broad.objects[0].highlight->areaFraction, 0.042f, 0.006f);
  EXPECT_NEAR(sharp.objects[0].highlight->areaFraction, 0.0014f, 0.001f);
  EXPECT_NE(broad.text.find("α 8: a large, bright highlight"), std::string::npos) << broad.text;
  EXPECT_NE(sharp.text.find("α 256: a small, bright highlight"), std::string::npos) << sharp.text;
}

TEST(SceneDescription, HighlightSizeShrinksAsShininessGrows) {
  float previous = 1.0f;
  for (float alpha : {2.0f, 8.0f, 16.0f, 32.0f, 64.0f, 256.0f}) {
    const SceneDescription d = describeScene(defaultWithShininess(alpha), kWide);
    ASSERT_TRUE(d.objects[0].highlight.has_value()) << "α " << alpha;
    EXPECT_LT(d.objects[0].highlight->areaFraction, previous) << "α " << alpha;
    previous = d.objects[0].highlight->areaFraction;
  }
  EXPECT_EQ(describeScene(defaultWithShininess(16.0f), kWide).objects[0].highlight->size, HighlightSize::Medium);
}

TEST(SceneDescription, NamesBlinnPhongAndPerVertexShading) {
  Scene s = defaultScene();
  s.lighting.model = LightingModel::BlinnPhong;
  const SceneDescription blinn = describeScene(s, kWide);
  EXPECT_EQ(blinn.text.rfind("Blue sphere, Blinn-Phong, α 32: ", 0), 0u) << blinn.text;
  // Blinn-Phong's n·h widens the lobe: the same α gives a larger highlight.
  EXPECT_EQ(blinn.objects[0].highlight->size, HighlightSize::Large);

  s.lighting.model = LightingModel::Phong;
  s.lighting.shading = ShadingMode::Vertex;
  const SceneDescription vertex = describeScene(s, kWide);
  EXPECT_EQ(vertex.text.rfind("Blue sphere, Phong per vertex, α 32: ", 0), 0u) << vertex.text;
  EXPECT_TRUE(vertex.objects[0].highlight.has_value());
}

TEST(SceneDescription, ColourIsNamedFromDiffuseReflectance) {
  Scene s = defaultScene();
  s.objects[0].material.kd = {0.9f, 0.1f, 0.1f};
  EXPECT_EQ(describeScene(s, kWide).text.rfind("Red sphere, Phong", 0), 0u);
  s.objects[0].material.kd = glm::vec3(0.5f);
  EXPECT_EQ(describeScene(s, kWide).text.rfind("Grey sphere, Phong", 0), 0u);

  EXPECT_EQ(colourName({1.0f, 0.0f, 0.0f}), "red");
  EXPECT_EQ(colourName({0.2f, 0.35f, 0.8f}), "blue");
  EXPECT_EQ(colourName({0.1f, 0.7f, 0.2f}), "green");
  EXPECT_EQ(colourName({0.9f, 0.8f, 0.1f}), "yellow");
  EXPECT_EQ(colourName({1.0f, 0.5f, 0.0f}), "orange");
  EXPECT_EQ(colourName({0.3f, 0.0f, 0.0f}), "dark red");
  EXPECT_EQ(colourName({0.6f, 0.8f, 1.0f}), "light blue");
  EXPECT_EQ(colourName(glm::vec3(0.8f)), "grey");
  EXPECT_EQ(colourName(glm::vec3(0.95f)), "white");
  EXPECT_EQ(colourName(glm::vec3(0.05f)), "black");
  EXPECT_EQ(colourName({0.55f, 0.5f, 0.5f}), "grey");  // a tint too faint to name
}

TEST(SceneDescription, ShininessIsWrittenWithoutTrailingZeros) {
  const SceneDescription d = describeScene(defaultWithShininess(7.5f), kWide);
  EXPECT_NE(d.text.find(", α 7.5: "), std::string::npos) << d.text;
  EXPECT_EQ(descriptionNumber(32.0f), "32");
  EXPECT_EQ(descriptionNumber(7.5f), "7.5");
  EXPECT_EQ(descriptionNumber(0.6f), "0.6");
  EXPECT_EQ(descriptionNumber(1.234f), "1.23");
  EXPECT_EQ(descriptionNumber(-2.25f), "-2.25");
  EXPECT_EQ(descriptionNumber(-0.004f), "0");
  EXPECT_EQ(descriptionNumber(-0.0f), "0");
  EXPECT_EQ(descriptionNumber(10000.0f), "10000");
}

TEST(SceneDescription, LightsArePlacedWithTwoDecimalsAtMost) {
  Scene s = defaultScene();
  s.lights[0].position = {-0.001f, 2.5f, 1.234f};
  Light directional;
  directional.type = LightType::Directional;
  directional.direction = {0.6f, 0.8f, -1.6f};
  s.lights.push_back(directional);
  const SceneDescription d = describeScene(s, kWide);
  ASSERT_EQ(d.lights.size(), 2u);
  EXPECT_EQ(d.lights[0].text, "light 1 at (0, 2.5, 1.23)");
  EXPECT_EQ(d.lights[1].text, "light 2 from direction (0.6, 0.8, -1.6)");
  EXPECT_NE(d.text.find("; light 1 at (0, 2.5, 1.23), light 2 from direction (0.6, 0.8, -1.6)"), std::string::npos)
      << d.text;
}

// Two lights: the highlight says whose it is. In the torus scene the cool
// directional light 2 makes the brightest one.
TEST(SceneDescription, HighlightNamesItsLightWhenThereAreSeveral) {
  const SceneDescription d = describeScene(findBuiltinScene("two-lights-torus").value(), kWide);
  ASSERT_TRUE(d.objects[0].highlight.has_value());
  EXPECT_EQ(d.objects[0].highlight->light, 1u);
  EXPECT_NE(d.text.find("highlight from light 2 "), std::string::npos) << d.text;
  EXPECT_EQ(d.objects[0].shape, "torus");
}

TEST(SceneDescription, SweepIsSummarisedNotListedInFull) {
  const SceneDescription d = describeScene(findBuiltinScene("shininess-sweep").value(), kWide);
  ASSERT_EQ(d.objects.size(), 10u);
  // Every object is described in the parts, only the first few in the text.
  EXPECT_EQ(occurrences(d.text, "highlight"), kDescribedObjects) << d.text;
  EXPECT_EQ(occurrences(d.text, "Blue sphere, α "), kDescribedObjects) << d.text;
  EXPECT_EQ(d.text.rfind("10 objects, Phong. Blue sphere, α 1: a large", 0), 0u) << d.text;
  EXPECT_NE(d.text.find("And 7 more blue spheres, α 10 to 1000. Light 1 from direction (0.6, 0.8, 1.6)"),
            std::string::npos)
      << d.text;
  for (const ObjectDescription& o : d.objects) {
    ASSERT_TRUE(o.highlight.has_value()) << "object " << o.index;
  }
  EXPECT_EQ(d.objects.front().highlight->size, HighlightSize::Large);
  EXPECT_EQ(d.objects.back().highlight->size, HighlightSize::Small);
  EXPECT_LT(d.objects.back().highlight->areaFraction, d.objects[5].highlight->areaFraction + 1e-6f);
}

TEST(SceneDescription, SummaryGroupsDifferentObjects) {
  Scene s = findBuiltinScene("shininess-sweep").value();
  s.objects[8].mesh = BuiltinMesh::Cube;
  s.objects[8].material.kd = {1.0f, 0.0f, 0.0f};
  s.objects[9].mesh = BuiltinMesh::Cube;
  s.objects[9].material.kd = {1.0f, 0.0f, 0.0f};
  const SceneDescription d = describeScene(s, kWide);
  EXPECT_NE(d.text.find("And 7 more: 5 blue spheres, 2 red cubes, α 10 to 1000."), std::string::npos) << d.text;
}

TEST(SceneDescription, EmptyUnlitAndAmbientOnlyScenesReadSensibly) {
  Scene empty = defaultScene();
  empty.objects.clear();
  EXPECT_EQ(describeScene(empty, kWide).text, "No objects; light 1 at (3, 4, 5)");

  Scene dark = defaultScene();
  dark.lights.clear();
  EXPECT_EQ(describeScene(dark, kWide).text, "Blue sphere, Phong, α 32: unlit; no lights");

  Scene ambient = defaultScene();
  ambient.lights[0].diffuse = glm::vec3(0.0f);
  ambient.lights[0].specular = glm::vec3(0.0f);
  const SceneDescription d = describeScene(ambient, kWide);
  EXPECT_TRUE(d.lights[0].ambientOnly);
  EXPECT_EQ(d.text,
            "Blue sphere, Phong, α 32: no visible highlight, ambient light only; light 1 at (3, 4, 5), ambient only");
}

TEST(SceneDescription, ObjectOutOfViewSaysSo) {
  Scene s = defaultScene();
  s.objects[0].transforms = {Translate{{30.0f, 0.0f, 0.0f}}};
  const SceneDescription d = describeScene(s, kWide);
  EXPECT_EQ(d.objects[0].visibleSamples, 0u);
  EXPECT_EQ(d.text, "Blue sphere, Phong, α 32: not in view; light 1 at (3, 4, 5)");
}

TEST(SceneDescription, GltfModelIsNamedAndSampledWhenItsMeshIsGiven) {
  Scene s = defaultScene();
  s.objects[0].mesh = GltfMeshRef{"models/teapot.gltf"};
  const SceneDescription unsampled = describeScene(s, kWide);
  EXPECT_EQ(unsampled.objects[0].shape, "glTF model teapot");
  EXPECT_FALSE(unsampled.objects[0].sampled);
  EXPECT_EQ(unsampled.text, "Blue glTF model teapot, Phong, α 32; light 1 at (3, 4, 5)");

  // The loaded mesh, as the viewer has it (a sphere stands in for it here).
  const TriangleMesh mesh = makeSphere();
  const TriangleMesh* meshes[] = {&mesh};
  const SceneDescription sampled = describeScene(s, s.camera, kWide, meshes);
  EXPECT_TRUE(sampled.objects[0].sampled);
  EXPECT_EQ(sampled.text,
            "Blue glTF model teapot, Phong, α 32: a small, bright highlight up and to the right of centre; light 1 at "
            "(3, 4, 5)");
}

TEST(SceneDescription, AnotherObjectHidesWhatIsBehindIt) {
  Scene s = defaultScene();
  SceneObject front = s.objects[0];
  front.material.kd = {1.0f, 0.0f, 0.0f};
  front.transforms = {Translate{{0.0f, 0.75f, 3.0f}}, Scale{glm::vec3(0.9f)}};  // between the eye and the sphere
  s.objects.push_back(front);
  const SceneDescription d = describeScene(s, kWide);
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_GT(d.objects[1].visibleSamples, d.objects[0].visibleSamples);
  const SceneDescription alone = describeScene(defaultScene(), kWide);
  EXPECT_LT(d.objects[0].visibleSamples, alone.objects[0].visibleSamples / 2);
}

TEST(SceneDescription, IsDeterministicAndLeavesTheSceneAlone) {
  const Scene s = findBuiltinScene("two-lights-torus").value();
  const SceneDescription a = describeScene(s, kWide);
  const SceneDescription b = describeScene(s, kWide);
  EXPECT_EQ(a.text, b.text);
  EXPECT_EQ(s, findBuiltinScene("two-lights-torus").value());
}

// A square view samples a square grid: the default sphere still reads the same.
TEST(SceneDescription, AspectChangesTheGridNotTheWords) {
  const std::string wide = describeScene(defaultScene(), kWide).text;
  EXPECT_EQ(describeScene(defaultScene(), 1.0f).text, wide);
  EXPECT_EQ(describeScene(defaultScene(), 4.0f / 3.0f).text, wide);
}

}  // namespace
}  // namespace lightlab

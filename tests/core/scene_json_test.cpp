#include "lightlab/scene_json.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <string_view>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::scene_json_tests {
namespace {

using test::vecNear;

constexpr std::string_view kSource = "test.json";

SceneParseResult parse(std::string_view text) {
  return parseScene(text, kSource);
}

// Exactly one error, at `keyPath`, from kSource, whose message contains every
// one of `words` (what was expected and, where it helps, what was found).
::testing::AssertionResult singleError(const SceneParseResult& r, std::string_view keyPath,
                                       std::initializer_list<std::string_view> words) {
  if (r.ok() || r.errors.size() != 1) {
    return ::testing::AssertionFailure() << "expected exactly one error, got " << r.errors.size()
                                         << (r.ok() ? " and a scene" : "") << ":\n"
                                         << r.describe();
  }
  const SceneError& e = r.errors[0];
  if (e.keyPath != keyPath) {
    return ::testing::AssertionFailure() << "error at '" << e.keyPath << "', expected at '" << keyPath
                                         << "': " << e.describe();
  }
  if (e.source != kSource) {
    return ::testing::AssertionFailure() << "source is '" << e.source << "'";
  }
  for (const std::string_view w : words) {
    if (e.message.find(w) == std::string::npos) {
      return ::testing::AssertionFailure() << "message '" << e.message << "' does not say '" << w << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

// A valid object with one field replaced, so each bad-input test changes
// exactly one thing.
std::string withMaterial(std::string_view material) {
  return R"({"objects": [{"mesh": "cube", "material": )" + std::string(material) + "}]}";
}
std::string withLight(std::string_view light) {
  return R"({"lights": [)" + std::string(light) + "]}";
}
std::string withTransform(std::string_view op) {
  return R"({"objects": [{"transforms": [)" + std::string(op) + "]}]}";
}

// --- Good input -------------------------------------------------------------

TEST(SceneJson, EmptyObjectGivesDefaultScene) {
  const SceneParseResult r = parse("{}");
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_TRUE(r.errors.empty());
  EXPECT_EQ(*r.scene, Scene{});
}

// The contract's defaults, spelled out.
TEST(SceneJson, DefaultsAreTheContracts) {
  const Scene s;
  EXPECT_EQ(s.version, 1);
  EXPECT_TRUE(vecNear(s.background, glm::vec3(0), 0.0f));
  EXPECT_TRUE(vecNear(s.camera.eye, {-7, 2.5f, 6}, 0.0f));
  EXPECT_TRUE(vecNear(s.camera.target, {0, 0, 0}, 0.0f));
  EXPECT_TRUE(vecNear(s.camera.up, {0, 1, 0}, 0.0f));
  EXPECT_EQ(s.camera.fovyDeg, 30.0f);
  EXPECT_EQ(s.camera.nearPlane, 1.0f);
  EXPECT_EQ(s.camera.farPlane, 100.0f);
  EXPECT_FALSE(s.camera.frame);
  EXPECT_EQ(s.lighting.model, LightingModel::Phong);
  EXPECT_EQ(s.lighting.shading, ShadingMode::Fragment);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  EXPECT_TRUE(vecNear(s.lights[0].position, {0, 3, 4}, 0.0f));
  EXPECT_TRUE(vecNear(s.lights[0].ambient, glm::vec3(0.2f), 0.0f));
  EXPECT_TRUE(vecNear(s.lights[0].diffuse, glm::vec3(1), 0.0f));
  EXPECT_TRUE(vecNear(s.lights[0].specular, glm::vec3(1), 0.0f));
  EXPECT_TRUE(vecNear(s.lights[0].attenuation, {1, 0, 0}, 0.0f));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh, MeshSource{BuiltinMesh::Cube});
  EXPECT_TRUE(vecNear(s.objects[0].material.ka, glm::vec3(0.8f), 0.0f));
  EXPECT_TRUE(vecNear(s.objects[0].material.kd, glm::vec3(0.8f), 0.0f));
  EXPECT_TRUE(vecNear(s.objects[0].material.ks, glm::vec3(1), 0.0f));
  EXPECT_EQ(s.objects[0].material.shininess, 32.0f);
}

constexpr std::string_view kContractExample = R"({
  "version": 1,
  "background": [0, 0, 0],
  "camera": { "eye": [-7, 2.5, 6], "target": [0, 0, 0], "up": [0, 1, 0],
              "fovy_deg": 30, "near": 1, "far": 100 },
  "lighting": { "model": "phong", "shading": "fragment" },
  "lights": [
    { "type": "point", "position": [0, 3, 4],
      "ambient": [0.2, 0.2, 0.2], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
      "attenuation": [1, 0, 0] },
    { "type": "directional", "direction": [0.5, 3.0, 4.0],
      "ambient": [0, 0, 0], "diffuse": [1, 1, 1], "specular": [1, 1, 1] }
  ],
  "objects": [
    { "mesh": "cube",
      "transforms": [ { "translate": [0, 1, 0] },
                      { "rotate": { "angle_deg": 90, "axis": [0, 0, 1] } },
                      { "scale": [1, 1, 1] } ],
      "material": { "ka": [1, 0, 0], "kd": [1, 0, 0], "ks": [1, 1, 1],
                    "shininess": 32 } }
  ]
})";

TEST(SceneJson, ContractExampleParses) {
  const SceneParseResult r = parse(kContractExample);
  ASSERT_TRUE(r.ok()) << r.describe();
  const Scene& s = *r.scene;
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[1].type, LightType::Directional);
  EXPECT_TRUE(vecNear(s.lights[1].direction, {0.5f, 3, 4}, 0.0f));
  EXPECT_TRUE(vecNear(s.lights[1].ambient, glm::vec3(0), 0.0f));
  ASSERT_EQ(s.objects.size(), 1u);
  const TransformStack expected{Translate{{0, 1, 0}}, Rotate{90, {0, 0, 1}}, Scale{{1, 1, 1}}};
  EXPECT_EQ(s.objects[0].transforms, expected);
  EXPECT_TRUE(vecNear(s.objects[0].material.ka, {1, 0, 0}, 0.0f));
  EXPECT_TRUE(vecNear(s.objects[0].material.kd, {1, 0, 0}, 0.0f));
}

TEST(SceneJson, SingleNumberMeansGrey) {
  const SceneParseResult r = parse(withMaterial(R"({"ka": 0.25, "kd": 0.5, "ks": 0})"));
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_TRUE(vecNear(r.scene->objects[0].material.ka, glm::vec3(0.25f), 0.0f));
  EXPECT_TRUE(vecNear(r.scene->objects[0].material.kd, glm::vec3(0.5f), 0.0f));
  EXPECT_TRUE(vecNear(r.scene->objects[0].material.ks, glm::vec3(0.0f), 0.0f));
}

TEST(SceneJson, BoundaryValuesAreAccepted) {
  const SceneParseResult r = parse(withMaterial(R"({"ka": [0, 1, 0], "shininess": 10000})"));
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.scene->objects[0].material.shininess, 10000.0f);
  EXPECT_TRUE(parse(withMaterial(R"({"shininess": 0})")).ok());
  EXPECT_TRUE(parse(withLight(R"({"attenuation": [0, 0, 1]})")).ok());
  EXPECT_TRUE(parse(R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}]})").ok());
  EXPECT_TRUE(parse(withTransform(R"({"scale": [-1, 2, 0.001]})")).ok());
}

TEST(SceneJson, MeshKinds) {
  const SceneParseResult r = parse(
      R"({"objects": [{"mesh": "cube"}, {"mesh": "sphere"}, {"mesh": "torus"}, {"mesh": "plane"},
                      {"mesh": {"gltf": "models/duck.gltf"}}]})");
  ASSERT_TRUE(r.ok()) << r.describe();
  ASSERT_EQ(r.scene->objects.size(), 5u);
  EXPECT_EQ(r.scene->objects[0].mesh, MeshSource{BuiltinMesh::Cube});
  EXPECT_EQ(r.scene->objects[1].mesh, MeshSource{BuiltinMesh::Sphere});
  EXPECT_EQ(r.scene->objects[2].mesh, MeshSource{BuiltinMesh::Torus});
  EXPECT_EQ(r.scene->objects[3].mesh, MeshSource{BuiltinMesh::Plane});
  EXPECT_EQ(r.scene->objects[4].mesh, MeshSource{GltfMeshRef{"models/duck.gltf"}});
}

// --- Bad input: one error each, named by its key path -----------------------

// Syntax errors carry line and column (1-based) in the message; the key path
// is empty since there is no document to walk. The stray "oops" starts at
// line 3, column 3.
TEST(SceneJsonError, InvalidJsonGivesLineAndColumn) {
  const SceneParseResult r = parse("{\n  \"version\": 1,\n  oops\n}");
  EXPECT_TRUE(singleError(r, "", {"invalid JSON", "line 3, column 3"}));
  // A trailing comma: the '}' at column 15 of line 1.
  EXPECT_TRUE(singleError(parse(R"({"version": 1,})"), "", {"invalid JSON", "line 1, column 15"}));
  EXPECT_TRUE(singleError(parse(""), "", {"invalid JSON", "line 1"}));
}

TEST(SceneJsonError, UnknownKeyIsNamedAtEveryDepth) {
  struct Case {
    std::string text;
    std::string keyPath;
    std::string_view expectedKey;  ///< the list of valid keys names the intended one
  };
  const Case cases[] = {
      {R"({"colour": [1, 0, 0]})", "colour", "background"},
      {R"({"camera": {"fov": 45}})", "camera.fov", "fovy_deg"},
      {R"({"lighting": {"modle": "phong"}})", "lighting.modle", "model"},
      {withLight(R"({"colour": 1})"), "lights[0].colour", "diffuse"},
      {R"({"lights": [{}, {"postion": [0, 1, 0]}]})", "lights[1].postion", "position"},
      {withMaterial(R"({"shinines": 32})"), "objects[0].material.shinines", "shininess"},
      {R"({"objects": [{"mseh": "cube"}]})", "objects[0].mseh", "mesh"},
      {withTransform(R"({"translat": [1, 0, 0]})"), "objects[0].transforms[0].translat", "translate"},
      {withTransform(R"({"rotate": {"angle_deg": 90, "axis": [0, 1, 0], "angel": 1}})"),
       "objects[0].transforms[0].rotate.angel", "angle_deg"},
      {R"({"objects": [{"mesh": {"gltf": "a.gltf", "scale": 2}}]})", "objects[0].mesh.scale", "gltf"},
  };
  for (const Case& c : cases) {
    EXPECT_TRUE(singleError(parse(c.text), c.keyPath, {"unknown key", c.expectedKey})) << c.text;
  }
}

TEST(SceneJsonError, WrongTypeSaysWhatWasExpected) {
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"shininess": "shiny"})")), "objects[0].material.shininess",
                          {"expected a number", "got a string"}));
  EXPECT_TRUE(singleError(parse(R"({"camera": [0, 0, 0]})"), "camera", {"expected an object", "got an array"}));
  EXPECT_TRUE(singleError(parse(R"({"background": [0, 0]})"), "background",
                          {"expected an array of 3 numbers", "an array of 2"}));
  EXPECT_TRUE(singleError(parse(withLight(R"({"position": [0, true, 0]})")), "lights[0].position[1]",
                          {"expected a number", "got a boolean"}));
  EXPECT_TRUE(singleError(parse(R"({"lights": {}})"), "lights", {"expected an array", "got an object"}));
  EXPECT_TRUE(singleError(parse(R"({"camera": {"frame": 1}})"), "camera.frame", {"true or false", "got a number"}));
  EXPECT_TRUE(singleError(parse("[]"), "", {"expected an object", "got an array"}));
}

TEST(SceneJsonError, ShininessAboveTenThousand) {
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"shininess": 10001})")), "objects[0].material.shininess",
                          {"at least 0", "at most 10000", "got 10001"}));
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"shininess": -1})")), "objects[0].material.shininess",
                          {"at least 0", "got -1"}));
}

TEST(SceneJsonError, ReflectanceAboveOne) {
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"kd": 1.5})")), "objects[0].material.kd", {"at most 1", "got 1.5"}));
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"kd": [0.5, 1.5, 0]})")), "objects[0].material.kd[1]",
                          {"at least 0 and at most 1", "got 1.5"}));
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"ks": [0, 0, -0.1]})")), "objects[0].material.ks[2]",
                          {"at least 0", "got -0.1"}));
}

TEST(SceneJsonError, NegativeLightComponent) {
  EXPECT_TRUE(singleError(parse(withLight(R"({"diffuse": [1, 1, -0.5]})")), "lights[0].diffuse[2]",
                          {"at least 0", "got -0.5"}));
  EXPECT_TRUE(singleError(parse(withLight(R"({"ambient": -1})")), "lights[0].ambient", {"at least 0", "got -1"}));
  EXPECT_TRUE(singleError(parse(withLight(R"({"attenuation": [1, -0.1, 0]})")), "lights[0].attenuation[1]",
                          {"at least 0", "got -0.1"}));
}

// JSON has no NaN or infinity literals, but 1e999 is valid JSON that no double
// holds, and 1e39 is a double that no float holds. Both are infinities once
// stored, and both are errors at their key path.
TEST(SceneJsonError, NumberOverflowingToInfinity) {
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"shininess": 1e999})")), "objects[0].material.shininess",
                          {"expected a finite number", "1e999"}));
  EXPECT_TRUE(
      singleError(parse(R"({"background": [0, -1e999, 0]})"), "background[1]", {"expected a finite number", "-1e999"}));
  EXPECT_TRUE(singleError(parse(R"({"camera": {"eye": [1e39, 0, 0]}})"), "camera.eye[0]", {"float", "1e+39"}));
  EXPECT_TRUE(singleError(parse(withTransform(R"({"translate": [0, 0, -1e300]})")),
                          "objects[0].transforms[0].translate[2]", {"float"}));
}

TEST(SceneJsonError, NaNIsNotJson) {
  EXPECT_TRUE(singleError(parse(withMaterial(R"({"shininess": NaN})")), "", {"invalid JSON"}));
}

TEST(SceneJsonError, NoLights) {
  EXPECT_TRUE(singleError(parse(R"({"lights": []})"), "lights", {"1 to 8 lights", "got 0"}));
}

TEST(SceneJsonError, NineLights) {
  EXPECT_TRUE(
      singleError(parse(R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})"), "lights", {"1 to 8 lights", "got 9"}));
}

TEST(SceneJsonError, NoObjects) {
  EXPECT_TRUE(singleError(parse(R"({"objects": []})"), "objects", {"at least one object"}));
}

TEST(SceneJsonError, ZeroRotationAxis) {
  EXPECT_TRUE(singleError(parse(withTransform(R"({"rotate": {"angle_deg": 90, "axis": [0, 0, 0]}})")),
                          "objects[0].transforms[0].rotate.axis", {"non-zero", "rotation axis"}));
}

TEST(SceneJsonError, RotationWithoutAngleOrAxis) {
  EXPECT_TRUE(singleError(parse(withTransform(R"({"rotate": {"axis": [0, 0, 1]}})")), "objects[0].transforms[0].rotate",
                          {"angle_deg"}));
}

TEST(SceneJsonError, ZeroScaleComponent) {
  EXPECT_TRUE(singleError(parse(withTransform(R"({"scale": [2, 0, 1]})")), "objects[0].transforms[0].scale[1]",
                          {"non-zero scale"}));
  // A single number is all three components: one error, at the key itself.
  EXPECT_TRUE(
      singleError(parse(withTransform(R"({"scale": 0})")), "objects[0].transforms[0].scale", {"non-zero scale"}));
}

TEST(SceneJsonError, TransformWithTwoOperations) {
  EXPECT_TRUE(singleError(parse(withTransform(R"({"translate": [1, 0, 0], "scale": 2})")), "objects[0].transforms[0]",
                          {"exactly one of"}));
}

TEST(SceneJsonError, AttenuationAllZero) {
  EXPECT_TRUE(
      singleError(parse(withLight(R"({"attenuation": [0, 0, 0]})")), "lights[0].attenuation", {"not all zero"}));
}

TEST(SceneJsonError, DirectionalLightWithPosition) {
  EXPECT_TRUE(singleError(parse(withLight(R"({"type": "directional", "position": [0, 1, 0]})")), "lights[0].position",
                          {"directional light has no position", "direction"}));
  // Key order in the file does not matter.
  EXPECT_TRUE(singleError(parse(withLight(R"({"position": [0, 1, 0], "type": "directional"})")), "lights[0].position",
                          {"directional light has no position"}));
}

TEST(SceneJsonError, DirectionalLightWithAttenuation) {
  EXPECT_TRUE(singleError(parse(withLight(R"({"type": "directional", "attenuation": [1, 0, 0]})")),
                          "lights[0].attenuation", {"only point lights"}));
}

TEST(SceneJsonError, PointLightWithDirection) {
  EXPECT_TRUE(singleError(parse(withLight(R"({"type": "point", "direction": [0, 1, 0]})")), "lights[0].direction",
                          {"point light has no direction"}));
}

TEST(SceneJsonError, ZeroLightDirection) {
  EXPECT_TRUE(singleError(parse(withLight(R"({"type": "directional", "direction": [0, 0, 0]})")), "lights[0].direction",
                          {"non-zero"}));
}

TEST(SceneJsonError, BadEnumStrings) {
  EXPECT_TRUE(singleError(parse(R"({"lighting": {"model": "blinn"}})"), "lighting.model",
                          {R"("phong", "blinn-phong")", R"(got "blinn")"}));
  EXPECT_TRUE(singleError(parse(R"({"lighting": {"shading": "pixel"}})"), "lighting.shading",
                          {R"("fragment", "vertex")", R"(got "pixel")"}));
  EXPECT_TRUE(singleError(parse(withLight(R"({"type": "spot"})")), "lights[0].type",
                          {R"("point", "directional")", R"(got "spot")"}));
  EXPECT_TRUE(singleError(parse(R"({"objects": [{"mesh": "teapot"}]})"), "objects[0].mesh",
                          {R"("cube", "sphere", "torus", "plane")", R"(got "teapot")"}));
  EXPECT_TRUE(singleError(parse(R"({"lighting": {"model": "Phong"}})"), "lighting.model", {R"(got "Phong")"}));
}

TEST(SceneJsonError, VersionTwo) {
  EXPECT_TRUE(singleError(parse(R"({"version": 2})"), "version", {"expected 1", "got 2"}));
  EXPECT_TRUE(singleError(parse(R"({"version": "1"})"), "version", {"expected 1"}));
}

TEST(SceneJsonError, MissingFile) {
  const std::filesystem::path missing = std::filesystem::path(::testing::TempDir()) / "lightlab-no-such-scene.json";
  std::filesystem::remove(missing);
  const SceneParseResult r = loadSceneFile(missing);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].source, missing.string());
  EXPECT_EQ(r.errors[0].keyPath, "");
  EXPECT_NE(r.errors[0].message.find("no such file"), std::string::npos) << r.describe();
}

TEST(SceneJsonError, FolderInsteadOfFile) {
  const SceneParseResult r = loadSceneFile(::testing::TempDir());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("folder"), std::string::npos) << r.describe();
}

TEST(SceneJsonError, FarNotBeyondNear) {
  EXPECT_TRUE(
      singleError(parse(R"({"camera": {"near": 5, "far": 2}})"), "camera.far", {"far greater than near (5)", "got 2"}));
  EXPECT_TRUE(singleError(parse(R"({"camera": {"near": 5, "far": 5}})"), "camera.far", {"far greater than near"}));
  // Against the default near of 1.
  EXPECT_TRUE(singleError(parse(R"({"camera": {"far": 0.5}})"), "camera.far", {"far greater than near (1)"}));
}

TEST(SceneJsonError, NonPositiveNear) {
  EXPECT_TRUE(singleError(parse(R"({"camera": {"near": 0}})"), "camera.near", {"greater than 0"}));
}

TEST(SceneJsonError, EyeOnTarget) {
  EXPECT_TRUE(singleError(parse(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})"), "camera.target",
                          {"different from the eye"}));
}

TEST(SceneJsonError, EmptyGltfPath) {
  EXPECT_TRUE(singleError(parse(R"({"objects": [{"mesh": {"gltf": ""}}]})"), "objects[0].mesh.gltf", {"file path"}));
}

TEST(SceneJsonError, DescribeNamesSourcePathAndMessage) {
  const SceneParseResult r = parse(withMaterial(R"({"shininess": 10001})"));
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].describe(),
            "test.json: objects[0].material.shininess: expected a number at least 0 and at most 10000, got 10001");
  EXPECT_EQ(r.describe(), r.errors[0].describe());
}

// One run reports every problem, not only the first.
TEST(SceneJsonError, AllErrorsInAFileAreReported) {
  const SceneParseResult r = parse(R"({
    "version": 2,
    "camera": {"fov": 45, "near": 10, "far": 1},
    "lights": [{"type": "spot"}, {"diffuse": [1, -1, 1]}],
    "objects": [{"material": {"shininess": 10001, "kd": 2}},
                {"mesh": "teapot", "transforms": [{"scale": [1, 0, 1]}]}]
  })");
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.scene.has_value());
  std::set<std::string> paths;
  for (const SceneError& e : r.errors) {
    paths.insert(e.keyPath);
  }
  const std::set<std::string> expected{"version",
                                       "camera.fov",
                                       "camera.far",
                                       "lights[0].type",
                                       "lights[1].diffuse[1]",
                                       "objects[0].material.shininess",
                                       "objects[0].material.kd",
                                       "objects[1].mesh",
                                       "objects[1].transforms[0].scale[1]"};
  EXPECT_EQ(paths, expected) << r.describe();
  EXPECT_EQ(r.errors.size(), expected.size()) << r.describe();
  // describe() has one line per error.
  const std::string described = r.describe();
  EXPECT_EQ(static_cast<std::size_t>(std::count(described.begin(), described.end(), '\n')) + 1, r.errors.size());
}

// --- Round trip -------------------------------------------------------------

void expectRoundTrip(const Scene& scene) {
  const std::string text = sceneToJson(scene);
  const SceneParseResult r = parse(text);
  ASSERT_TRUE(r.ok()) << r.describe() << "\n" << text;
  EXPECT_EQ(*r.scene, scene) << text;
  // And the text is stable: writing the read scene gives the same text.
  EXPECT_EQ(sceneToJson(*r.scene), text);
}

TEST(SceneJsonRoundTrip, DefaultScene) {
  expectRoundTrip(Scene{});
}

Scene richScene() {
  Scene s;
  s.background = {0.1f, 0.2f, 0.3f};
  s.camera.eye = {-7.25f, 2.5f, 6.1f};
  s.camera.target = {0.1f, -0.2f, 1.0f / 3.0f};
  s.camera.up = {0, 2, 0.1f};
  s.camera.fovyDeg = 47.5f;
  s.camera.nearPlane = 0.01f;
  s.camera.farPlane = 12345.6f;
  s.camera.frame = true;
  s.lighting.model = LightingModel::BlinnPhong;
  s.lighting.shading = ShadingMode::Vertex;
  s.lighting.normalisation = SpecularNormalisation::Energy;

  Light point;
  point.position = {1.5f, -2, 0.1f};
  point.ambient = glm::vec3(0.1f);
  point.diffuse = {0.3f, 0.7f, 1};
  point.specular = glm::vec3(4.5f);
  point.attenuation = {1, 0.09f, 0.032f};
  Light directional;
  directional.type = LightType::Directional;
  directional.direction = {-0.3f, 1, 0.25f};
  directional.ambient = glm::vec3(0);
  directional.diffuse = {0.9f, 0.8f, 0.7f};
  directional.specular = glm::vec3(1e-7f);
  Light quadratic;
  quadratic.position = {0, 100, 0};
  quadratic.attenuation = {0, 0, 0.0001f};
  Light second = directional;
  second.direction = {0, 0, 1};
  s.lights = {point, directional, quadratic, second};

  SceneObject cube;
  cube.transforms = {Translate{{0, 1, 0}}, Rotate{90, {0, 0, 1}}, Scale{{1, 1, 1}}};
  cube.material = Material{{1, 0, 0}, {1, 0, 0}, {1, 1, 1}, 32};
  SceneObject duck;
  duck.mesh = GltfMeshRef{"models/duck with space.gltf"};
  duck.transforms = {Scale{{-1, 2.5f, 0.1f}}, Rotate{-1234.5f, {1, 2, 3}}, Translate{{0.1f, 0.2f, 0.3f}},
                     Rotate{0.1f, {0, 0, 5}}};
  duck.material = Material{glm::vec3(0.1f), {0.2f, 0.3f, 0.4f}, glm::vec3(0), 0.1f};
  SceneObject sphere;
  sphere.mesh = BuiltinMesh::Sphere;
  sphere.transforms = {Translate{{std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(),
                                  -std::numeric_limits<float>::min()}}};
  sphere.material.shininess = 10000;
  SceneObject torus;
  torus.mesh = BuiltinMesh::Torus;
  torus.material.shininess = 0;
  SceneObject plane;
  plane.mesh = BuiltinMesh::Plane;
  plane.transforms = {};
  s.objects = {cube, duck, sphere, torus, plane};
  return s;
}

TEST(SceneJsonRoundTrip, RichScene) {
  expectRoundTrip(richScene());
}

// A light switched to the other type keeps stale fields the file does not
// store; they take no part in the equation, so the round trip still holds.
TEST(SceneJsonRoundTrip, LightSwitchedBetweenTypesKeepsItsMeaning) {
  Scene scene;
  Light point;
  point.type = LightType::Point;
  point.direction = {7.0f, -1.0f, 2.0f};  // stale: not used by a point light
  Light directional;
  directional.type = LightType::Directional;
  directional.direction = {1.0f, 2.0f, 3.0f};
  directional.position = {9.0f, 9.0f, 9.0f};      // stale
  directional.attenuation = {1.0f, 0.5f, 0.25f};  // stale
  scene.lights = {point, directional};
  expectRoundTrip(scene);
  // Fields that do take part still count.
  Light moved = point;
  moved.position += glm::vec3(1.0f);
  EXPECT_FALSE(moved == point);
  Light turned = directional;
  turned.direction.x += 1.0f;
  EXPECT_FALSE(turned == directional);
}

// Found by the scene fuzzer: an override's bytes are not UTF-8-checked by the
// JSON parser, and turning them into messages or files must not throw.
TEST(SceneOverride, InvalidUtf8ValueGivesErrorsNotExceptions) {
  const SceneParseResult version = parseScene("{}", "x", {SceneOverride{"version", "\x8f"}});
  EXPECT_FALSE(version.ok());
  ASSERT_FALSE(version.errors.empty());
  EXPECT_EQ(version.errors[0].keyPath, "version");
  const SceneParseResult path = parseScene("{}", "x", {SceneOverride{"objects[0].mesh.gltf", "model\xff.glb"}});
  ASSERT_TRUE(path.ok()) << path.describe();
  EXPECT_NO_THROW((void)sceneToJson(*path.scene));
}

// Shortest round-tripping decimals: 0.1f is written as 0.1, not as the
// double nearest to it (0.10000000149011612).
TEST(SceneJsonRoundTrip, WritesShortestDecimals) {
  Scene s;
  s.objects[0].material.shininess = 0.1f;
  const std::string text = sceneToJson(s);
  EXPECT_NE(text.find("0.1"), std::string::npos);
  EXPECT_EQ(text.find("0.10000000149011612"), std::string::npos) << text;
}

TEST(SceneJsonRoundTrip, ThroughAFile) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "lightlab-roundtrip-scene.json";
  {
    std::ofstream out(file, std::ios::binary);
    out << sceneToJson(richScene());
  }
  const SceneParseResult r = loadSceneFile(file);
  std::filesystem::remove(file);
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(*r.scene, richScene());
}

// --- Overrides --------------------------------------------------------------

TEST(SceneOverride, ParsesKeyPathAndValue) {
  const auto o = parseOverride("objects[0].material.shininess=128");
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->keyPath, "objects[0].material.shininess");
  EXPECT_EQ(o->value, "128");
  const auto eq = parseOverride("lights[0].type=a=b");
  ASSERT_TRUE(eq.has_value());
  EXPECT_EQ(eq->keyPath, "lights[0].type");
  EXPECT_EQ(eq->value, "a=b");
  EXPECT_FALSE(parseOverride("no-equals-sign").has_value());
  EXPECT_FALSE(parseOverride("=128").has_value());
}

TEST(SceneOverride, SetsShininess) {
  const auto o = parseOverride("objects[0].material.shininess=128");
  ASSERT_TRUE(o.has_value());
  const SceneParseResult r = parseScene(kContractExample, kSource, {*o});
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.scene->objects[0].material.shininess, 128.0f);
  // Nothing else changed.
  Scene expected = *parse(kContractExample).scene;
  expected.objects[0].material.shininess = 128.0f;
  EXPECT_EQ(*r.scene, expected);
}

TEST(SceneOverride, BareWordIsAString) {
  const auto o = parseOverride("lighting.model=blinn-phong");
  ASSERT_TRUE(o.has_value());
  const SceneParseResult r = parseScene(kContractExample, kSource, {*o});
  ASSERT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.scene->lighting.model, LightingModel::BlinnPhong);
}

TEST(SceneOverride, CreatesMissingObjectsAndTakesJsonValues) {
  const SceneParseResult r =
      parseScene("{}", kSource,
                 {*parseOverride("objects[0].material.kd=[0.1,0.2,0.3]"), *parseOverride("lighting.shading=vertex"),
                  *parseOverride("objects[1].mesh=sphere")});
  ASSERT_TRUE(r.ok()) << r.describe();
  ASSERT_EQ(r.scene->objects.size(), 2u);
  EXPECT_TRUE(vecNear(r.scene->objects[0].material.kd, {0.1f, 0.2f, 0.3f}, 0.0f));
  EXPECT_EQ(r.scene->objects[1].mesh, MeshSource{BuiltinMesh::Sphere});
  EXPECT_EQ(r.scene->lighting.shading, ShadingMode::Vertex);
}

// An override is validated like the file: the same key path and message.
TEST(SceneOverride, OutOfRangeValueGivesTheNormalValidationError) {
  const SceneParseResult r =
      parseScene(kContractExample, kSource, {*parseOverride("objects[0].material.shininess=10001")});
  EXPECT_TRUE(singleError(r, "objects[0].material.shininess", {"at least 0 and at most 10000", "got 10001"}));
  EXPECT_TRUE(singleError(parseScene(kContractExample, kSource, {*parseOverride("lighting.model=blinn")}),
                          "lighting.model", {R"(got "blinn")"}));
  EXPECT_TRUE(singleError(parseScene(kContractExample, kSource, {*parseOverride("objects[0].material.shinines=1")}),
                          "objects[0].material.shinines", {"unknown key"}));
}

TEST(SceneOverride, IndexPastTheEndIsAnError) {
  const SceneParseResult r = parseScene(kContractExample, kSource, {*parseOverride("lights[5].type=point")});
  EXPECT_TRUE(singleError(r, "lights[5].type", {"past the end"}));
}

TEST(SceneOverride, PathThroughANonObjectIsAnError) {
  const SceneParseResult r = parseScene(kContractExample, kSource, {*parseOverride("version.major=1")});
  EXPECT_TRUE(singleError(r, "version.major", {"not an object"}));
}

}  // namespace
}  // namespace lightlab::scene_json_tests

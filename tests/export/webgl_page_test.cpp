#include "export/webgl_page.hpp"
#include "export/export_meshes.hpp"
#include "render/lighting_variant.hpp"
#include "render/mesh_library.hpp"
#include "render/shader_source.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/scene_link.hpp"
#include "lightlab/transform.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>  // getpid

namespace lightlab {
namespace {

WebglPageTemplates shippedTemplates() {
  std::string error;
  const std::optional<WebglPageTemplates> t = loadWebglPageTemplates(ShaderFileSource(), &error);
  EXPECT_TRUE(t) << error;
  return t.value_or(WebglPageTemplates{});
}

WebglPageInput inputFor(const Scene& scene) {
  MeshLibrary library;
  ExportMeshes meshes = collectExportMeshes(scene, library, LIGHTLAB_TEST_DATA_DIR);
  EXPECT_TRUE(meshes.ok());
  return {scene, std::move(meshes.meshes), std::move(meshes.objectMeshes), meshes.sceneBounds, "test"};
}

WebglPage pageFor(const Scene& scene) {
  WebglPage page = makeWebglPage(inputFor(scene), shippedTemplates());
  EXPECT_TRUE(page.ok()) << (page.errors.empty() ? "" : page.errors.front());
  return page;
}

Light pointLight(glm::vec3 position, glm::vec3 attenuation = {1.0f, 0.0f, 0.0f}) {
  Light l;
  l.position = position;
  l.attenuation = attenuation;
  return l;
}

Light directionalLight(glm::vec3 direction) {
  Light l;
  l.type = LightType::Directional;
  l.direction = direction;
  return l;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The numbers of the JavaScript array after `key: [` in the page.
std::vector<float> numbersAfter(const std::string& html, const std::string& key) {
  const auto at = html.find(key + ": [");
  EXPECT_NE(at, std::string::npos) << key;
  std::vector<float> out;
  if (at == std::string::npos) {
    return out;
  }
  std::istringstream in(html.substr(at + key.size() + 3, html.find(']', at) - at - key.size() - 3));
  std::string item;
  while (std::getline(in, item, ',')) {
    out.push_back(std::strtof(item.c_str(), nullptr));
  }
  return out;
}

// The bytes of the base64 string after `key: '` in the page.
std::string bytesAfter(const std::string& html, const std::string& key) {
  const auto at = html.find(key + ": '") + key.size() + 3;
  std::string error;
  const std::optional<std::string> bytes = decodeBase64Url(html.substr(at, html.find('\'', at) - at), &error);
  EXPECT_TRUE(bytes) << error;
  return bytes.value_or("");
}

TEST(WebglPage, APhongPageHoldsPhongsSpecularTermAndNotBlinnsHalfway) {
  const WebglPage page = pageFor(Scene{});
  EXPECT_TRUE(has(page.fragmentShader, "vec3 r = 2.0 * nDotL * n - l;   // r = 2(n·l)n − l"));
  EXPECT_TRUE(has(page.fragmentShader, "// att k_s L_s max(r·v, 0)^α"));
  EXPECT_FALSE(has(page.fragmentShader, "halfway"));
  EXPECT_FALSE(has(page.html, "@if"));
  EXPECT_FALSE(has(page.html, "${"));
}

TEST(WebglPage, ABlinnPhongPageHoldsTheHalfwayVectorAndNotPhongsReflection) {
  Scene scene;
  scene.lighting.model = LightingModel::BlinnPhong;
  const WebglPage page = pageFor(scene);
  EXPECT_TRUE(has(page.fragmentShader, "vec3 h = safeNormalize(l + v);"));
  EXPECT_TRUE(has(page.fragmentShader, "// att k_s L_s max(n·h, 0)^α"));
  EXPECT_FALSE(has(page.fragmentShader, "vec3 r ="));
}

TEST(WebglPage, PerVertexShadingLightsInTheVertexShaderAndPerFragmentInTheFragmentShader) {
  Scene scene;
  const WebglPage perFragment = pageFor(scene);
  EXPECT_TRUE(has(perFragment.fragmentShader, "vec3 shade(vec3 p, vec3 normal)"));
  EXPECT_FALSE(has(perFragment.vertexShader, "shade("));
  scene.lighting.shading = ShadingMode::Vertex;
  const WebglPage perVertex = pageFor(scene);
  EXPECT_TRUE(has(perVertex.vertexShader, "v_Color = shade("));
  EXPECT_FALSE(has(perVertex.fragmentShader, "shade("));
  EXPECT_TRUE(has(perVertex.fragmentShader, "vec3 colour = v_Color;"));
}

TEST(WebglPage, UsesTheSlidesNames) {
  const WebglPage page = pageFor(Scene{});
  for (const char* name : {"attribute vec4 a_Position;", "attribute vec3 a_Normal;", "uniform mat4 u_MvpMatrix;",
                           "uniform mat4 u_ModelMatrix;", "uniform mat3 u_NormalMatrix;"}) {
    EXPECT_TRUE(has(page.vertexShader, name)) << name;
  }
  for (const char* name : {"uniform vec3 u_LightPosition[1];", "uniform vec3 u_AmbientLight[1];",
                           "uniform vec3 u_LightColor[1];", "uniform vec3 u_EyePosition;"}) {
    EXPECT_TRUE(has(page.fragmentShader, name)) << name;
  }
}

TEST(WebglPage, LightArraysHoldTheScenesLightsOfEachKindPointLightsFirst) {
  Scene scene;
  scene.lights = {directionalLight({0, 1, 0}), pointLight({1, 2, 3}), pointLight({4, 5, 6})};
  scene.lights[0].ambient = glm::vec3(0.5f);
  const WebglPage page = pageFor(scene);
  EXPECT_TRUE(has(page.fragmentShader, "uniform vec3 u_LightPosition[2];"));
  EXPECT_TRUE(has(page.fragmentShader, "uniform vec3 u_LightDirection[1];"));
  EXPECT_TRUE(has(page.fragmentShader, "uniform vec3 u_AmbientLight[3];"));
  EXPECT_TRUE(has(page.fragmentShader, "u_AmbientLight[2 + i]"));
  EXPECT_EQ(numbersAfter(page.html, "u_LightPosition"), (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(numbersAfter(page.html, "u_AmbientLight"),
            (std::vector<float>{0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.5f, 0.5f, 0.5f}));

  scene.lights = {pointLight({1, 2, 3})};
  const WebglPage pointsOnly = pageFor(scene);
  EXPECT_FALSE(has(pointsOnly.fragmentShader, "u_LightDirection"));
  scene.lights = {directionalLight({0, 1, 0})};
  const WebglPage directionalOnly = pageFor(scene);
  EXPECT_FALSE(has(directionalOnly.fragmentShader, "u_LightPosition"));
  EXPECT_FALSE(has(directionalOnly.html, "u_LightPosition"));
}

TEST(WebglPage, AttenuationIsComputedOnlyWhenAPointLightHasIt) {
  Scene scene;
  scene.lights = {pointLight({1, 2, 3}), pointLight({4, 5, 6})};
  EXPECT_FALSE(has(pageFor(scene).fragmentShader, "u_Attenuation"));
  scene.lights[1].attenuation = {1.0f, 0.5f, 0.25f};
  const WebglPage page = pageFor(scene);
  EXPECT_TRUE(has(page.fragmentShader, "uniform vec3 u_Attenuation[2];"));
  EXPECT_TRUE(has(page.fragmentShader, "// 1/(a + b·d + c·d²)"));
  EXPECT_EQ(numbersAfter(page.html, "u_Attenuation"), (std::vector<float>{1, 0, 0, 1, 0.5f, 0.25f}));
}

TEST(WebglPage, TheNormalMatrixIsTheInverseTransposeOfTheModelMatrixUnderNonUniformScale) {
  Scene scene;
  scene.objects[0].transforms = {Translate{glm::vec3{1, 2, 3}}, Rotate{35.0f, {1, 1, 0}},
                                 Scale{glm::vec3{1.8f, 0.5f, 1.0f}}};
  const glm::mat4 m = scene.objects[0].modelMatrix();
  const std::vector<float> model = numbersAfter(pageFor(scene).html, "u_ModelMatrix");
  const std::vector<float> normal = numbersAfter(pageFor(scene).html, "u_NormalMatrix");
  ASSERT_EQ(model.size(), 16u);
  ASSERT_EQ(normal.size(), 9u);
  glm::mat4 pageModel;
  glm::mat3 pageNormal;
  std::memcpy(&pageModel[0][0], model.data(), sizeof pageModel);
  std::memcpy(&pageNormal[0][0], normal.data(), sizeof pageNormal);
  EXPECT_EQ(pageModel, m);  // column-major, exactly the floats core computed
  // N·n stays perpendicular to every tangent M·t of the surface.
  for (const auto& [n, t] :
       {std::pair{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}, {glm::vec3(0, 1, 1), glm::vec3(0, 1, -1)}}) {
    EXPECT_NEAR(glm::dot(pageNormal * n, glm::mat3(m) * t), 0.0f, 1e-5f);
  }
}

TEST(WebglPage, MeshBytesReadBackAsTheMeshLightLabDraws) {
  const WebglPage page = pageFor(Scene{});  // the default object is the slides' cube
  const TriangleMesh cube = makeCube();
  const std::string positions = bytesAfter(page.html, "positions");
  const std::string normals = bytesAfter(page.html, "normals");
  const std::string indices = bytesAfter(page.html, "indices");
  ASSERT_EQ(positions.size(), cube.positions.size() * 12);
  ASSERT_EQ(indices.size(), cube.indices.size() * 2);
  EXPECT_EQ(std::memcmp(positions.data(), cube.positions.data(), positions.size()), 0);
  EXPECT_EQ(std::memcmp(normals.data(), cube.normals.data(), normals.size()), 0);
  for (std::size_t i = 0; i < cube.indices.size(); ++i) {
    std::uint16_t index = 0;
    std::memcpy(&index, indices.data() + 2 * i, 2);
    EXPECT_EQ(index, cube.indices[i]);
  }
}

TEST(WebglPage, ObjectsOfOneMeshShareItsData) {
  Scene scene;
  scene.objects = {SceneObject{BuiltinMesh::Sphere, {}, {}}, SceneObject{BuiltinMesh::Sphere, {}, {}},
                   SceneObject{BuiltinMesh::Cube, {}, {}}};
  const WebglPageInput input = inputFor(scene);
  EXPECT_EQ(input.meshes.size(), 2u);
  EXPECT_EQ(input.objectMeshes, (std::vector<std::size_t>{0, 0, 1}));
}

TEST(WebglPage, AMeshOverTheVertexLimitIsRefusedNamingTheLimit) {
  Scene scene;
  WebglPageInput input = inputFor(scene);
  input.meshes[0].name = "models/scan.glb";
  input.meshes[0].mesh.positions.resize(kMaxExportMeshVertices + 1);
  input.meshes[0].mesh.normals.resize(kMaxExportMeshVertices + 1);
  const WebglPage page = makeWebglPage(input, shippedTemplates());
  ASSERT_EQ(page.errors.size(), 1u);
  EXPECT_EQ(page.errors[0],
            "objects[0]: models/scan.glb: 65537 vertices; an exported page draws at most 65536 per mesh (16-bit "
            "indices, which WebGL 1 draws without an extension)");
  EXPECT_TRUE(page.html.empty());
  input.meshes[0].mesh.positions.resize(kMaxExportMeshVertices);
  input.meshes[0].mesh.normals.resize(kMaxExportMeshVertices);
  EXPECT_TRUE(makeWebglPage(input, shippedTemplates()).ok());
}

TEST(WebglPage, MeshesOverTheTotalLimitAreRefused) {
  Scene scene;
  scene.objects.assign(5, SceneObject{});
  WebglPageInput input = inputFor(scene);
  input.meshes.assign(5, input.meshes[0]);
  for (std::size_t i = 0; i < 5; ++i) {
    input.meshes[i].mesh.positions.resize(kMaxExportMeshVertices);
    input.meshes[i].mesh.normals.resize(kMaxExportMeshVertices);
    input.objectMeshes[i] = i;
  }
  const WebglPage page = makeWebglPage(input, shippedTemplates());
  ASSERT_EQ(page.errors.size(), 1u);
  EXPECT_EQ(page.errors[0], "the scene's meshes have 327680 vertices in all; an exported page holds at most 262144");
}

TEST(WebglPage, AnObjectWithoutANormalMatrixIsRefused) {
  Scene scene;
  scene.objects[0].transforms = {Scale{glm::vec3{1.0f, 0.0f, 1.0f}}};
  const WebglPage page = makeWebglPage(inputFor(scene), shippedTemplates());
  ASSERT_EQ(page.errors.size(), 1u);
  EXPECT_EQ(page.errors[0], "objects[0]: the model matrix is singular (a zero scale?); it has no normal matrix");
}

TEST(WebglPage, ATemplateThatDoesNotExpandIsAnErrorAndNoPage) {
  WebglPageTemplates broken = shippedTemplates();
  broken.lighting += "@if NO_SUCH_FLAG\n@endif\n";
  const WebglPage page = makeWebglPage(inputFor(Scene{}), broken);
  ASSERT_FALSE(page.ok());
  EXPECT_TRUE(has(page.errors[0], "lighting.glsl:")) << page.errors[0];
  EXPECT_TRUE(has(page.errors[0], "no flag named NO_SUCH_FLAG")) << page.errors[0];
  EXPECT_TRUE(page.html.empty());
}

TEST(WebglPage, FetchesNothing) {
  const WebglPage page = pageFor(Scene{});
  for (const char* outside : {"http:", "https:", "<link", " src=", "import ", "fetch(", "XMLHttpRequest"}) {
    EXPECT_FALSE(has(page.html, outside)) << outside;
  }
}

TEST(WebglPage, AFramedCameraWritesTheBoundsLightLabFrames) {
  Scene scene;
  scene.camera.frame = true;
  scene.objects[0].transforms = {Translate{glm::vec3{2, 0, 0}}, Scale{glm::vec3{3, 1, 1}}};
  const WebglPage page = pageFor(scene);
  EXPECT_EQ(numbersAfter(page.html, "centre"), (std::vector<float>{2, 0, 0}));
  EXPECT_TRUE(has(page.html, "radius: " + std::to_string(0.5f * glm::length(glm::vec3(6, 2, 2))).substr(0, 5)));
  scene.camera.frame = false;
  EXPECT_FALSE(has(pageFor(scene).html, "bounds"));
}

TEST(ExportMeshes, AGltfModelsNodeMatricesAreBakedIntoItsMesh) {
  Scene scene;
  scene.objects[0].mesh = GltfMeshRef{"gltf-samples/Box.gltf"};
  MeshLibrary library;
  const ExportMeshes meshes = collectExportMeshes(scene, library, LIGHTLAB_TEST_DATA_DIR);
  ASSERT_TRUE(meshes.ok()) << meshes.errors.front();
  const ResolvedMesh& resolved = library.resolve(scene.objects[0].mesh, LIGHTLAB_TEST_DATA_DIR);
  ASSERT_EQ(meshes.meshes.size(), 1u);
  const TriangleMesh& baked = meshes.meshes[0].mesh;
  EXPECT_EQ(baked.bounds(), resolved.bounds);  // the Box's root node turns it a quarter about x
  for (const glm::vec3& n : baked.normals) {
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);  // a rotation keeps unit normals unit
  }
}

TEST(ExportMeshes, AModelThatCannotBeLoadedIsNamedWithItsObject) {
  Scene scene;
  scene.objects[0].mesh = GltfMeshRef{"no-such-model.gltf"};
  MeshLibrary library;
  const ExportMeshes meshes = collectExportMeshes(scene, library, LIGHTLAB_TEST_DATA_DIR);
  ASSERT_EQ(meshes.errors.size(), 1u);
  EXPECT_TRUE(meshes.errors[0].starts_with("objects[0]: ")) << meshes.errors[0];
  EXPECT_TRUE(has(meshes.errors[0], "no-such-model.gltf")) << meshes.errors[0];
}

// ---- every variant's shaders through glslangValidator, as GLSL ES 1.00 with Appendix A's limits ----

std::string run(const std::string& command) {
  std::string out;
  if (FILE* p = popen((command + " 2>&1").c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, p)) {
      out += buffer;
    }
    const int status = pclose(p);
    if (status != 0) {
      out += "\n(exit status " + std::to_string(status) + ")";
      return out;
    }
    return {};
  }
  return "cannot run " + command;
}

// glslangValidator's default limits with WebGL 1's (GLSL ES 1.00's Appendix A): only
// constant-index-expressions index arrays, loops of the form for (i = a; i < b; i++).
std::filesystem::path appendixALimits(const std::filesystem::path& folder) {
  std::filesystem::path conf = folder / "es100.conf";
  std::string defaults;
  if (FILE* p = popen((std::string(LIGHTLAB_GLSLANG_VALIDATOR) + " -c").c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, p)) {
      std::string line = buffer;
      for (const char* limit :
           {"nonInductiveForLoops", "whileLoops", "doWhileLoops", "generalUniformIndexing",
            "generalAttributeMatrixVectorIndexing", "generalVaryingIndexing", "generalSamplerIndexing",
            "generalVariableIndexing", "generalConstantMatrixVectorIndexing"}) {
        if (line.starts_with(std::string(limit) + " ")) {
          line = std::string(limit) + " 0\n";
        }
      }
      defaults += line;
    }
    pclose(p);
  }
  std::ofstream(conf) << defaults;
  return conf;
}

// One folder a process: CTest runs each test as its own process, two at a
// time (-j2), and the folder is removed at the end (one test's removal took
// the other's files away, and its compile failed).
const std::filesystem::path kGlslFolder =
    std::filesystem::temp_directory_path() / ("lightlab-export-glsl-" + std::to_string(getpid()));

bool haveGlslangValidator() {
  return std::strlen(LIGHTLAB_GLSLANG_VALIDATOR) > 0 && std::filesystem::exists(LIGHTLAB_GLSLANG_VALIDATOR);
}

// glslangValidator's complaints about `text` as a GLSL ES 1.00 shader of `stage` ("vert", "frag") with
// WebGL 1's limits: empty when it compiles. Its files are in kGlslFolder.
std::string es100Problems(const std::string& stage, const std::string& text) {
  const std::filesystem::path conf = kGlslFolder / "es100.conf";
  if (!std::filesystem::exists(conf)) {
    std::filesystem::create_directories(kGlslFolder);
    appendixALimits(kGlslFolder);
  }
  const std::filesystem::path file = kGlslFolder / ("page." + stage);
  std::ofstream(file) << "#version 100\n" << text;
  return run(std::string(LIGHTLAB_GLSLANG_VALIDATOR) + " " + conf.string() + " " + file.string());
}

TEST(WebglPageGlsl, EveryVariantCompilesAsGlslEs100WithWebgl1sLimits) {
  ASSERT_TRUE(haveGlslangValidator()) << "glslangValidator is missing: scripts/install-deps.sh installs glslang-tools";
  const std::vector<std::vector<Light>> lightSets = {
      {pointLight({1, 2, 3})},
      {directionalLight({0, 1, 0}), directionalLight({1, 0, 0})},
      {pointLight({1, 2, 3}, {1, 0.5f, 0.25f}), directionalLight({0, 1, 0}), pointLight({4, 5, 6})},
  };
  int compiled = 0;
  for (const LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
    for (const ShadingMode shading : {ShadingMode::Fragment, ShadingMode::Vertex}) {
      for (const SpecularNormalisation energy : {SpecularNormalisation::None, SpecularNormalisation::Energy}) {
        for (const std::vector<Light>& lights : lightSets) {
          Scene scene;
          scene.lighting = {model, shading, energy};
          scene.lights = lights;
          const WebglPage page = pageFor(scene);
          for (const auto& [stage, text] : {std::pair{"vert", &page.vertexShader}, {"frag", &page.fragmentShader}}) {
            EXPECT_EQ(es100Problems(stage, *text), "")
                << "the " << stage << " shader of " << describe(lightingVariantFor(scene.lighting, lights)) << ":\n"
                << *text;
            ++compiled;
          }
        }
      }
    }
  }
  EXPECT_EQ(compiled, 48);
  std::filesystem::remove_all(kGlslFolder);
}

// ---- assignment starters (--starter): no GL here; the cases' pixels are made up ----

constexpr int kFakeSize = 8;

// `scene`'s page as a starter of the built-in exercise `id`: each case's
// reference pixels (r, g, b) = (x, y, case) and its mask the pixels with x > y.
WebglPageInput starterInputFor(const Scene& scene, const std::string& id) {
  WebglPageInput input = inputFor(scene);
  const std::optional<Exercise> exercise = findBuiltinExercise(id);
  EXPECT_TRUE(exercise) << id;
  StarterInput starter{exercise.value_or(Exercise{}), "builtin:" + id, {}, kFakeSize};
  MeshLibrary library;
  for (const ExerciseCase& c : starter.exercise.cases) {
    StarterCase sc{c.name, c.hint, c.scene, {}, {}, {}};
    ExportMeshes meshes = collectExportMeshes(c.scene, library, {});
    for (const std::size_t m : meshes.objectMeshes) {
      sc.objectMeshes.push_back(input.meshes.size());
      input.meshes.push_back(meshes.meshes[m]);
    }
    for (int y = 0; y < kFakeSize; ++y) {
      for (int x = 0; x < kFakeSize; ++x) {
        sc.reference.insert(sc.reference.end(), {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y),
                                                 static_cast<std::uint8_t>(starter.cases.size()), 255});
        sc.mask.push_back(x > y ? 1 : 0);
      }
    }
    starter.cases.push_back(std::move(sc));
  }
  input.starter = std::move(starter);
  return input;
}

Scene sceneOfModel(LightingModel model) {
  Scene scene;
  scene.lighting.model = model;
  return scene;
}

// The starter's text of the script element `id`.
std::string scriptText(const std::string& html, const std::string& id) {
  const auto at = html.find("<script id=\"" + id + "\"");
  EXPECT_NE(at, std::string::npos) << id;
  const auto from = html.find('\n', at) + 1;
  return at == std::string::npos ? "" : html.substr(from, html.find("</script>", from) - from);
}

// What the starter's JavaScript compiles: the shader with the student's code in place of the marked line.
std::string withStudentCode(std::string shader, const std::string& code) {
  const auto at = shader.find(kYourFunctionLine);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) {
    shader.replace(at, kYourFunctionLine.size(),
                   "float lightlabPow(float x, float y) { return pow(abs(x), y); } "
                   "vec2 lightlabPow(vec2 x, vec2 y) { return pow(abs(x), y); } "
                   "vec3 lightlabPow(vec3 x, vec3 y) { return pow(abs(x), y); } "
                   "vec4 lightlabPow(vec4 x, vec4 y) { return pow(abs(x), y); }\n"
                   "#define pow(x, y) lightlabPow(x, y)\n" +
                       code + "\n#undef pow");
  }
  return shader;
}

const std::vector<std::pair<std::string, LightingModel>> kStarterExercises = {
    {"exercise-point-light", LightingModel::Phong},
    {"exercise-normal-matrix", LightingModel::Phong},
    {"exercise-phong-specular", LightingModel::Phong},
    {"exercise-attenuation", LightingModel::Phong},
    {"exercise-blinn-phong", LightingModel::BlinnPhong}};

TEST(StarterPage, HoldsTheStubAndItsTodoAndCallsItInPlaceOfTheShippedTerm) {
  for (const auto& [id, model] : kStarterExercises) {
    const WebglPage page = makeWebglPage(starterInputFor(sceneOfModel(model), id), shippedTemplates());
    ASSERT_TRUE(page.ok()) << id << ": " << page.errors.front();
    const Exercise e = *findBuiltinExercise(id);
    const std::string yours = scriptText(page.html, "your-function");
    EXPECT_TRUE(yours.starts_with("// TODO: " + e.title + " (builtin:" + id + "): write this function.\n")) << yours;
    EXPECT_TRUE(yours.ends_with(e.stub.substr(0, e.stub.size() - 1))) << yours;
    const std::string name(e.seam().name);
    const std::string& stage = name == "worldNormal" ? page.vertexShader : page.fragmentShader;
    EXPECT_TRUE(has(stage, std::string(kYourFunctionLine))) << id;
    EXPECT_TRUE(has(stage, name + "(")) << id << " never calls " << name << ":\n" << stage;
    EXPECT_FALSE(has(page.html, "@if")) << id;
    EXPECT_FALSE(has(page.html, "${")) << id;
  }
  // The answer is not in the page: the Phong starter has no reflection vector of its own.
  const WebglPage phong = makeWebglPage(starterInputFor(Scene{}, "exercise-phong-specular"), shippedTemplates());
  EXPECT_FALSE(has(phong.fragmentShader, "vec3 r = 2.0 * nDotL * n - l;"));
  EXPECT_TRUE(has(phong.fragmentShader, "float spec = specularTerm(n, l, v, u_Shininess);"));
}

TEST(StarterPage, APlainPageHasNoneOfTheStartersParts) {
  const WebglPage page = pageFor(Scene{});
  for (const char* part : {"your-function", "check", "lightlabPow", "goes here", "refusals"}) {
    EXPECT_FALSE(has(page.html, part)) << part;
  }
}

TEST(StarterPage, TheCasesReferencePixelsAreTheMaskedOnesBottomRowFirst) {
  const WebglPage page = makeWebglPage(starterInputFor(Scene{}, "exercise-phong-specular"), shippedTemplates());
  ASSERT_TRUE(page.ok()) << page.errors.front();
  const std::string mask = bytesAfter(page.html, "mask");
  const std::string reference = bytesAfter(page.html, "reference");
  ASSERT_EQ(mask.size(), static_cast<std::size_t>(kFakeSize * kFakeSize / 8));
  std::size_t k = 0;
  for (int p = 0; p < kFakeSize * kFakeSize; ++p) {
    const int x = p % kFakeSize;
    const int y = kFakeSize - 1 - p / kFakeSize;  // the page's pixel p is readPixels', bottom row first
    const bool set = (static_cast<unsigned char>(mask[static_cast<std::size_t>(p / 8)]) >> (p % 8) & 1U) != 0;
    EXPECT_EQ(set, x > y) << p;
    if (set) {
      ASSERT_LT(3 * k + 1, reference.size());
      EXPECT_EQ(reference[3 * k], static_cast<char>(x)) << p;
      EXPECT_EQ(reference[3 * k + 1], static_cast<char>(y)) << p;
      ++k;
    }
  }
  EXPECT_EQ(reference.size(), 3 * k);
}

TEST(StarterPage, ACaseLitOtherwiseThanTheSceneHasShadersOfItsOwn) {
  // exercise-normal-matrix's cases: a directional light per vertex, a point light per vertex, a directional
  // light per fragment; the default scene has a point light per fragment.
  const WebglPage page = makeWebglPage(starterInputFor(Scene{}, "exercise-normal-matrix"), shippedTemplates());
  ASSERT_TRUE(page.ok()) << page.errors.front();
  EXPECT_TRUE(has(scriptText(page.html, "case-1-vertex-shader"), "v_Color = shade("));
  EXPECT_TRUE(has(scriptText(page.html, "case-3-fragment-shader"), "vec3 colour = shade(v_Position, v_Normal);"));
  EXPECT_TRUE(has(page.html, "shaders: ['case-2-vertex-shader', 'case-2-fragment-shader']"));
  // exercise-phong-specular's cases are all lit as the default scene: they draw with the page's own shaders.
  const WebglPage same = makeWebglPage(starterInputFor(Scene{}, "exercise-phong-specular"), shippedTemplates());
  ASSERT_TRUE(same.ok()) << same.errors.front();
  EXPECT_FALSE(has(same.html, "case-1-vertex-shader"));
  std::size_t own = 0;
  for (auto at = same.html.find("shaders: ['vertex-shader', 'fragment-shader']"); at != std::string::npos;
       at = same.html.find("shaders: ['vertex-shader', 'fragment-shader']", at + 1)) {
    ++own;
  }
  EXPECT_EQ(own, 3u);
}

TEST(StarterPage, ASceneThatNeverCallsTheFunctionIsRefused) {
  const WebglPage blinn = makeWebglPage(
      starterInputFor(sceneOfModel(LightingModel::BlinnPhong), "exercise-phong-specular"), shippedTemplates());
  ASSERT_FALSE(blinn.ok());
  EXPECT_TRUE(blinn.html.empty());
  EXPECT_TRUE(blinn.errors.front().starts_with("lighting.model: exercise-phong-specular's specularTerm"))
      << blinn.errors.front();
  Scene directional;
  directional.lights = {directionalLight({0, 1, 0})};
  const WebglPage none = makeWebglPage(starterInputFor(directional, "exercise-point-light"), shippedTemplates());
  ASSERT_FALSE(none.ok());
  EXPECT_TRUE(none.errors.front().starts_with("lights: exercise-point-light's pointLightColor")) << none.errors.front();
}

// Every starter's shaders, of the scene and of each case, compiled by glslangValidator as GLSL ES 1.00 with
// WebGL 1's limits, with each built-in exercise's stub, solution and mistakes in place, as the page splices them.
TEST(StarterPageGlsl, EveryStartersShadersCompileWithItsStubSolutionAndMistakesAsGlslEs100) {
  ASSERT_TRUE(haveGlslangValidator()) << "glslangValidator is missing: scripts/install-deps.sh installs glslang-tools";
  int compiled = 0;
  for (const auto& [id, model] : kStarterExercises) {
    const WebglPage page = makeWebglPage(starterInputFor(sceneOfModel(model), id), shippedTemplates());
    ASSERT_TRUE(page.ok()) << id;
    std::vector<std::string> codes = {findBuiltinExercise(id)->stub};
    for (const auto& f :
         std::filesystem::directory_iterator(std::filesystem::path(LIGHTLAB_TEST_DATA_DIR) / "exercises" / id)) {
      std::ifstream in(f.path());
      codes.push_back(std::string(std::istreambuf_iterator<char>(in), {}));
    }
    std::vector<std::pair<std::string, std::string>> shaders = {{"vert", page.vertexShader},
                                                                {"frag", page.fragmentShader}};
    for (std::size_t k = 1; k <= 3; ++k) {
      for (const char* stage : {"vertex", "fragment"}) {
        const std::string name = "case-" + std::to_string(k) + "-" + stage + "-shader";
        if (has(page.html, "<script id=\"" + name + "\"")) {
          shaders.emplace_back(stage[0] == 'v' ? "vert" : "frag", scriptText(page.html, name));
        }
      }
    }
    for (const auto& [stage, text] : shaders) {
      if (!has(text, std::string(kYourFunctionLine))) {
        continue;
      }
      for (const std::string& code : codes) {
        EXPECT_EQ(es100Problems(stage, withStudentCode(text, code)), "") << id << "'s " << stage << " shader with\n"
                                                                         << code;
        ++compiled;
      }
    }
  }
  EXPECT_GE(compiled, 5 * 3);
  std::filesystem::remove_all(kGlslFolder);
}

}  // namespace
}  // namespace lightlab

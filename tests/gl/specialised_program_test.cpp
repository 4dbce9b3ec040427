// The specialised lighting programs (render/lighting_variant,
// render/program_cache): each variant that changes the shader's code path
// agrees with core's CPU reference within 3/255; the cache builds a variant
// once and gives the same program back; a reload empties it and keeps the
// last good programs when the new text fails; and broken variants of the
// specialised code paths are caught by the same comparison.

#include "cpu_reference.hpp"
#include "gl_test_environment.hpp"
#include "test_scenes.hpp"

#include "render/offscreen_render.hpp"
#include "render/program_cache.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/image_comparison.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::testing::specialised_program_tests {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr int kEdgeMargin = 2;

struct Agreement {
  ImageComparison comparison;
  std::size_t covered = 0;  // compared pixels that show an object
  std::vector<std::string> problems;
};

// Renders `scene` through `renderer` and compares the interior pixels with
// core's CPU reference of `reference` (the same scene unless a term view is
// drawn: then the scene whose equation is that term alone).
Agreement agreement(SceneRenderer& renderer, const Scene& scene, const Scene& reference,
                    const RenderOptions& options = {}) {
  MeshLibrary meshes;
  std::string error;
  RenderReport report;
  const auto gpu = renderOffscreen(renderer, scene, meshes, ".", kWidth, kHeight, options, &report, &error);
  EXPECT_TRUE(gpu) << error;
  std::vector<TriangleMesh> objectMeshes;
  std::vector<bool> flat;
  for (const SceneObject& o : reference.objects) {
    const BuiltinMesh m = std::get<BuiltinMesh>(o.mesh);
    objectMeshes.push_back(makeBuiltinMesh(m, meshes.tessellation()));
    flat.push_back(m == BuiltinMesh::Cube || m == BuiltinMesh::Plane);
  }
  const ReferenceImage cpu = renderReference(reference, reference.camera, objectMeshes, flat, kWidth, kHeight);
  const std::vector<bool> interior = interiorMask(cpu, kEdgeMargin);
  std::vector<std::uint8_t> mask(interior.size());
  Agreement a;
  for (std::size_t i = 0; i < interior.size(); ++i) {
    mask[i] = interior[i] ? 1 : 0;
    a.covered += interior[i] && cpu.faceId[i] >= 0 ? 1 : 0;
  }
  if (gpu) {
    a.comparison = compareImages(gpu->pixels, cpu.rgba, kWidth, kHeight, kImageTolerance, mask);
  }
  a.problems = report.problems;
  return a;
}

std::vector<Light> eightPointLights() {
  std::vector<Light> lights;
  for (int i = 0; i < 8; ++i) {
    const float a = static_cast<float>(i) * 0.785398f;
    lights.push_back(pointLight({3.0f * std::cos(a), 2.0f, 3.0f * std::sin(a)}, glm::vec3(0.25f), {1.0f, 0.1f, 0.02f}));
  }
  return lights;
}

// Point and directional lights interleaved, so the upload's sorting by type
// is exercised (the program takes points first).
std::vector<Light> mixedLights() {
  return {directionalLight({-1, 1, 0.5f}, {0.3f, 0.4f, 0.8f}), pointLight({2, 2, 3}, {0.8f, 0.6f, 0.4f}, {1, 0.1f, 0}),
          directionalLight({0.5f, 0.2f, 1}, {0.3f, 0.2f, 0.1f}), pointLight({-2, 1, 3}, {0.2f, 0.5f, 0.3f})};
}

Scene with(Scene s, LightingModel model, ShadingMode shading,
           SpecularNormalisation normalisation = SpecularNormalisation::None) {
  s.lighting.model = model;
  s.lighting.shading = shading;
  s.lighting.normalisation = normalisation;
  return s;
}

// The scene whose whole equation is `term` of `s`: the other coefficients zero.
Scene onlyTerm(Scene s, TermView term) {
  for (SceneObject& o : s.objects) {
    if (term != TermView::Ambient)
      o.material.ka = glm::vec3(0.0f);
    if (term != TermView::Diffuse)
      o.material.kd = glm::vec3(0.0f);
    if (term != TermView::Specular)
      o.material.ks = glm::vec3(0.0f);
  }
  return s;
}

struct VariantCase {
  std::string name;
  Scene scene;
  TermView terms = TermView::All;
  LightingVariant expected;  // the variant the draw must have used
};

void PrintTo(const VariantCase& c, std::ostream* os) {
  *os << c.name;
}

LightingVariant variant(int points, int directionals, LightingModel model, ShadingMode shading,
                        SpecularNormalisation normalisation = SpecularNormalisation::None,
                        TermView terms = TermView::All) {
  return {points, directionals, model, shading, normalisation, terms};
}

std::vector<VariantCase> variantCases() {
  using LM = LightingModel;
  using SM = ShadingMode;
  const Scene sphere1 = base({object(BuiltinMesh::Sphere, {}, 24.0f)}, {pointLight({2, 3, 4})});
  const Scene sphere8 = base({object(BuiltinMesh::Sphere, {}, 40.0f)}, eightPointLights());
  const Scene cube8 = base({object(BuiltinMesh::Cube, {Rotate{30, {0, 1, 0}}}, 12.0f)}, eightPointLights());
  const Scene mixed = base({object(BuiltinMesh::Torus, {Scale{{1.5f, 1.5f, 1.5f}}}, 30.0f)}, mixedLights());
  Scene directionalOnly = base({object(BuiltinMesh::Sphere, {}, 16.0f)},
                               {directionalLight({1, 1, 1}, glm::vec3(0.6f)), directionalLight({-1, 0.5f, 1})});
  Scene energy = base({object(BuiltinMesh::Sphere, {}, 60.0f)}, mixedLights());
  energy.objects[0].material.ks = glm::vec3(0.1f);

  std::vector<VariantCase> cases;
  for (LM model : {LM::Phong, LM::BlinnPhong}) {
    for (SM shading : {SM::Fragment, SM::Vertex}) {
      const std::string suffix =
          std::string(model == LM::Phong ? "_phong" : "_blinn") + (shading == SM::Fragment ? "_fragment" : "_vertex");
      cases.push_back(
          {"sphere_one_point" + suffix, with(sphere1, model, shading), TermView::All, variant(1, 0, model, shading)});
      cases.push_back({"sphere_eight_points" + suffix, with(sphere8, model, shading), TermView::All,
                       variant(8, 0, model, shading)});
      cases.push_back(
          {"cube_eight_points" + suffix, with(cube8, model, shading), TermView::All, variant(8, 0, model, shading)});
      cases.push_back({"torus_two_points_two_directional" + suffix, with(mixed, model, shading), TermView::All,
                       variant(2, 2, model, shading)});
      cases.push_back({"sphere_two_directional" + suffix, with(directionalOnly, model, shading), TermView::All,
                       variant(0, 2, model, shading)});
      cases.push_back({"sphere_energy_normalised_mixed" + suffix,
                       with(energy, model, shading, SpecularNormalisation::Energy), TermView::All,
                       variant(2, 2, model, shading, SpecularNormalisation::Energy)});
    }
  }
  for (SM shading : {SM::Fragment, SM::Vertex}) {
    const std::string suffix = shading == SM::Fragment ? "_fragment" : "_vertex";
    for (auto [term, name] : {std::pair{TermView::Ambient, "ambient"}, std::pair{TermView::Diffuse, "diffuse"},
                              std::pair{TermView::Specular, "specular"}}) {
      cases.push_back({std::string("torus_mixed_only_") + name + suffix, with(mixed, LM::Phong, shading), term,
                       variant(2, 2, LM::Phong, shading, SpecularNormalisation::None, term)});
    }
  }
  cases.push_back({"sphere_energy_only_specular_blinn",
                   with(energy, LM::BlinnPhong, SM::Fragment, SpecularNormalisation::Energy), TermView::Specular,
                   variant(2, 2, LM::BlinnPhong, SM::Fragment, SpecularNormalisation::Energy, TermView::Specular)});
  return cases;
}

class SpecialisedProgram : public ::testing::TestWithParam<VariantCase> {};

TEST_P(SpecialisedProgram, AgreesWithCoreWithin3Of255) {
  SceneRenderer* renderer = sharedRenderer();
  ASSERT_TRUE(renderer);
  const VariantCase& c = GetParam();
  RenderOptions options;
  options.terms = c.terms;
  const Scene reference = c.terms == TermView::All ? c.scene : onlyTerm(c.scene, c.terms);
  const Agreement a = agreement(*renderer, c.scene, reference, options);
  EXPECT_TRUE(a.problems.empty()) << a.problems.front();
  EXPECT_TRUE(renderer->programs().contains(c.expected)) << "drawn without the program of " << describe(c.expected);
  EXPECT_GT(a.covered, static_cast<std::size_t>(kWidth * kHeight / 50)) << "object barely visible";
  EXPECT_TRUE(a.comparison.allWithin()) << c.name << ": " << a.comparison.pixels - a.comparison.within << " of "
                                        << a.comparison.pixels << " interior pixels differ by more than 3/255, worst "
                                        << a.comparison.worst << " at pixel " << a.comparison.firstFailing;
}

INSTANTIATE_TEST_SUITE_P(Variants, SpecialisedProgram, ::testing::ValuesIn(variantCases()),
                         [](const ::testing::TestParamInfo<VariantCase>& param) { return param.param.name; });

TEST(LightingVariant, CountsTheFirstEightLightsByTypeAndUploadsPointsFirst) {
  std::vector<Light> lights = mixedLights();  // D P D P
  for (int i = 0; i < 6; ++i) {
    lights.push_back(pointLight({0, 0, static_cast<float>(i)}));
  }
  lights[8].type = LightType::Directional;  // beyond the eighth: not used
  const LightingVariant v = lightingVariantFor(LightingSettings{}, lights);
  EXPECT_EQ(v.pointLights, 6);
  EXPECT_EQ(v.directionalLights, 2);
  const LightUploadOrder order = lightUploadOrder(lights);
  EXPECT_EQ(std::vector<int>(order.begin(), order.end()), (std::vector<int>{1, 3, 4, 5, 6, 7, 0, 2}));
}

TEST(LightingVariant, LikelyNextOnesStayWithinEightLightsAndExcludeItself) {
  const LightingVariant full = variant(8, 0, LightingModel::Phong, ShadingMode::Fragment);
  const auto next = likelyNextVariants(full);
  ASSERT_FALSE(next.empty());
  EXPECT_EQ(next[0], variant(8, 0, LightingModel::BlinnPhong, ShadingMode::Fragment));
  EXPECT_EQ(next[1], variant(8, 0, LightingModel::Phong, ShadingMode::Vertex));
  for (const LightingVariant& n : next) {
    EXPECT_NE(n, full);
    EXPECT_LE(n.pointLights + n.directionalLights, 8) << describe(n);
    EXPECT_GE(n.directionalLights, 0) << describe(n);
  }
}

// ---- The cache ----

TEST(ProgramCache, TheSameVariantGivesTheSameProgramBuiltOnce) {
  ASSERT_TRUE(sharedRenderer());  // the context is current
  ProgramCache cache(ShaderFileSource(), "phong.vert", "phong.frag");
  const LightingVariant a = variant(1, 0, LightingModel::Phong, ShadingMode::Fragment);
  const LightingVariant b = variant(1, 1, LightingModel::Phong, ShadingMode::Fragment);
  std::string error;
  const gl::Program* first = cache.get(a, &error);
  ASSERT_TRUE(first) << error;
  const GLuint id = first->id();
  EXPECT_EQ(cache.get(a, &error), first);
  EXPECT_EQ(cache.get(a, &error)->id(), id);
  EXPECT_EQ(cache.buildCount(), 1u);
  const gl::Program* other = cache.get(b, &error);
  ASSERT_TRUE(other) << error;
  EXPECT_NE(other->id(), id);
  EXPECT_EQ(cache.buildCount(), 2u);
  EXPECT_EQ(cache.get(a, &error)->id(), id);
  EXPECT_EQ(cache.buildCount(), 2u);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(ProgramCache, BuildsTheLikelyNextVariantsOneAtATimeAhead) {
  ASSERT_TRUE(sharedRenderer());
  ProgramCache cache(ShaderFileSource(), "phong.vert", "phong.frag");
  const LightingVariant v = variant(2, 1, LightingModel::Phong, ShadingMode::Fragment);
  cache.planAhead(v);
  EXPECT_TRUE(cache.hasPlannedWork());
  EXPECT_TRUE(cache.buildOneAhead());  // the variant itself first
  EXPECT_EQ(cache.buildCount(), 1u);
  EXPECT_TRUE(cache.contains(v));
  EXPECT_TRUE(cache.buildOneAhead());
  EXPECT_EQ(cache.buildCount(), 2u);
  EXPECT_TRUE(cache.contains(variant(2, 1, LightingModel::BlinnPhong, ShadingMode::Fragment)));
  while (cache.buildOneAhead()) {
  }
  EXPECT_FALSE(cache.hasPlannedWork());
  EXPECT_EQ(cache.size(), likelyNextVariants(v).size() + 1);
  const std::size_t built = cache.buildCount();
  std::string error;
  EXPECT_TRUE(cache.get(variant(2, 1, LightingModel::Phong, ShadingMode::Vertex), &error)) << error;
  EXPECT_EQ(cache.buildCount(), built) << "a variant built ahead was built again when asked for";
}

// The shipped shaders in a folder of their own, `edit` applied to lighting.glsl.
fs::path shaderFolder(const std::string& name) {
  fs::path folder = fs::temp_directory_path() / ("lightlab-cache-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const ShaderFileSource shipped;
  for (const char* file :
       {"lighting.glsl", "phong.vert", "phong.frag", "flat_color.vert", "flat_color.frag", "heat_map.glsl"}) {
    std::ofstream(folder / file) << shipped.read(file).value_or("");
  }
  return folder;
}

void replaceIn(const fs::path& file, const std::string& correct, const std::string& broken) {
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = text.find(correct);
  ASSERT_NE(at, std::string::npos) << "'" << correct << "' not found in " << file;
  text.replace(at, correct.size(), broken);
  std::ofstream(file) << text;
}

TEST(ProgramCache, HotReloadEmptiesItAndKeepsTheLastGoodProgramsWhenTheNewTextFails) {
  ASSERT_TRUE(sharedRenderer());
  const fs::path folder = shaderFolder("reload");
  std::string error;
  auto renderer = SceneRenderer::create(ShaderFileSource(folder), &error);
  ASSERT_TRUE(renderer) << error;
  const Scene points = base({object(BuiltinMesh::Sphere, {}, 24.0f)}, {pointLight({2, 3, 4})});
  const Scene mixed = base({object(BuiltinMesh::Torus, {Scale{{1.5f, 1.5f, 1.5f}}}, 30.0f)}, mixedLights());
  const Scene blinnPoints = with(points, LightingModel::BlinnPhong, ShadingMode::Fragment);
  EXPECT_TRUE(agreement(*renderer, mixed, mixed).comparison.allWithin());
  EXPECT_TRUE(agreement(*renderer, blinnPoints, blinnPoints).comparison.allWithin());
  EXPECT_TRUE(agreement(*renderer, points, points).comparison.allWithin());
  EXPECT_EQ(renderer->programs().size(), 3u);

  // Unchanged text: the cache is emptied but for the variant drawn last, rebuilt from the files.
  ASSERT_TRUE(renderer->reloadShaders(&error)) << error;
  EXPECT_EQ(renderer->programs().size(), 1u);
  EXPECT_TRUE(renderer->programs().contains(lightingVariantFor(points.lighting, points.lights)));

  // Text that does not compile: the reload fails naming the file, every program stays.
  EXPECT_TRUE(agreement(*renderer, mixed, mixed).comparison.allWithin());
  replaceIn(folder / "lighting.glsl", "vec3 sum = vec3(0.0);", "vec3 sum = vec3(0.0)");
  error.clear();
  EXPECT_FALSE(renderer->reloadShaders(&error));
  EXPECT_NE(error.find("lighting.glsl"), std::string::npos) << error;
  EXPECT_EQ(renderer->programs().size(), 2u);
  const Agreement kept = agreement(*renderer, mixed, mixed);
  EXPECT_TRUE(kept.problems.empty());
  EXPECT_TRUE(kept.comparison.allWithin());

  // Text that compiles for the variant drawn last (points only) but not for
  // directional lights: the reload succeeds; the mixed scene then draws with
  // its last good program, and the report says why.
  std::ofstream(folder / "lighting.glsl") << ShaderFileSource().read("lighting.glsl").value_or("");
  replaceIn(folder / "lighting.glsl", "vec3 l = safeNormalize(u_DirectionalLights[i].direction);",
            "vec3 l = safeNormalize(u_DirectionalLights[i].direction)");
  EXPECT_TRUE(agreement(*renderer, points, points).comparison.allWithin());
  ASSERT_TRUE(renderer->reloadShaders(&error)) << error;
  const Agreement fallback = agreement(*renderer, mixed, mixed);
  ASSERT_EQ(fallback.problems.size(), 1u);
  EXPECT_NE(fallback.problems[0].find("lighting.glsl"), std::string::npos) << fallback.problems[0];
  EXPECT_NE(fallback.problems[0].find("last program that built"), std::string::npos) << fallback.problems[0];
  EXPECT_TRUE(fallback.comparison.allWithin());
  fs::remove_all(folder);
}

// ---- Broken specialised code paths: the comparison catches each ----

struct BrokenPath {
  std::string name;
  std::string correct;
  std::string broken;
  Scene scene;
  TermView terms = TermView::All;
};

void PrintTo(const BrokenPath& b, std::ostream* os) {
  *os << b.name;
}

class BrokenSpecialisedPath : public ::testing::TestWithParam<BrokenPath> {};

TEST_P(BrokenSpecialisedPath, AgreementTestDetectsIt) {
  ASSERT_TRUE(sharedRenderer());
  const BrokenPath& b = GetParam();
  const fs::path folder = shaderFolder("broken-" + b.name);
  replaceIn(folder / "lighting.glsl", b.correct, b.broken);
  std::string error;
  auto renderer = SceneRenderer::create(ShaderFileSource(folder), &error);
  ASSERT_TRUE(renderer) << error;
  RenderOptions options;
  options.terms = b.terms;
  const Agreement a =
      agreement(*renderer, b.scene, b.terms == TermView::All ? b.scene : onlyTerm(b.scene, b.terms), options);
  EXPECT_TRUE(a.problems.empty());
  EXPECT_GT(a.comparison.worst, kImageTolerance) << "the broken variant '" << b.name << "' went unnoticed";
  EXPECT_GT(a.comparison.pixels - a.comparison.within, 20u);
  fs::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, BrokenSpecialisedPath,
    ::testing::Values(BrokenPath{"directional_light_reversed", "safeNormalize(u_DirectionalLights[i].direction)",
                                 "safeNormalize(-u_DirectionalLights[i].direction)",
                                 base({object(BuiltinMesh::Torus, {Scale{{1.5f, 1.5f, 1.5f}}}, 30.0f)}, mixedLights())},
                      BrokenPath{"last_point_light_skipped", "sum += pointLightShare(7, p, n, v);", "",
                                 base({object(BuiltinMesh::Sphere, {}, 40.0f)}, eightPointLights())},
                      BrokenPath{"energy_factor_dropped", "spec *= u_SpecularScale;", "",
                                 with(base({object(BuiltinMesh::Sphere, {}, 60.0f)}, {pointLight({2, 3, 4})}),
                                      LightingModel::Phong, ShadingMode::Fragment, SpecularNormalisation::Energy)},
                      BrokenPath{"diffuse_view_adds_ambient", "return diffuse;", "return diffuse + ambient;",
                                 base({object(BuiltinMesh::Sphere, {}, 24.0f)}, {pointLight({2, 3, 4})}),
                                 TermView::Diffuse}),
    [](const ::testing::TestParamInfo<BrokenPath>& param) { return param.param.name; });

}  // namespace
}  // namespace lightlab::testing::specialised_program_tests

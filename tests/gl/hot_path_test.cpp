// The renderer's hot path (issue 13): a frame that draws what the last one
// drew allocates nothing, and a drag on a large model's simplified copy does
// not cost the full mesh's GPU copy. This binary counts every C++ heap
// allocation (allocation_counter.cpp).

#include "allocation_counter.hpp"
#include "gl/framebuffer.hpp"
#include "gl_test_environment.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"
#include "test_scenes.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace lightlab::testing {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

Scene builtin(std::string_view id) {
  const std::optional<Scene> scene = findBuiltinScene(id);
  EXPECT_TRUE(scene) << "no built-in scene " << id;
  return scene.value_or(Scene{});
}

struct HotPathCase {
  std::string name;
  Scene scene;
  RenderOptions options;
};

std::vector<HotPathCase> hotPathCases() {
  std::vector<HotPathCase> cases;
  cases.push_back({"DefaultScene", builtin("default"), {}});
  cases.push_back({"ShininessSweep", builtin("shininess-sweep"), {}});

  // Eight lights of both types, Blinn-Phong with energy normalisation (the
  // per-object scale), the attenuation term view and the light markers: every
  // branch of a draw that sets uniforms by name.
  Scene eight = builtin("default");
  eight.lights.clear();
  for (int i = 0; i < 6; ++i) {
    eight.lights.push_back(pointLight({static_cast<float>(i) - 2.5f, 2.0f, 3.0f}, glm::vec3(0.2f), {1, 0.1f, 0.02f}));
  }
  eight.lights.push_back(directionalLight({-1, 1, 0.5f}, glm::vec3(0.2f)));
  eight.lights.push_back(directionalLight({1, 0.5f, 1}, glm::vec3(0.2f)));
  eight.lighting.model = LightingModel::BlinnPhong;
  eight.lighting.normalisation = SpecularNormalisation::Energy;
  RenderOptions marked;
  marked.terms = TermView::Attenuation;
  marked.termLight = 2;
  marked.drawLightMarkers = true;
  marked.drawDirectionalMarkers = true;
  cases.push_back({"EightMixedLightsWithMarkers", eight, marked});

  Scene model = builtin("default");
  model.objects[0].mesh = GltfMeshRef{"Box.gltf"};
  cases.push_back({"GltfModel", model, {}});
  return cases;
}

void PrintTo(const HotPathCase& c, std::ostream* os) {
  *os << c.name;
}

class HotPathTest : public ::testing::TestWithParam<HotPathCase> {};

TEST_P(HotPathTest, DrawingTheSameSceneAgainAllocatesNothing) {
  SceneRenderer& renderer = *sharedRenderer();
  const HotPathCase& c = GetParam();
  const std::filesystem::path samples = std::filesystem::path(LIGHTLAB_TEST_DATA_DIR) / "gltf-samples";
  gl::Framebuffer target(kWidth, kHeight);
  ASSERT_TRUE(target.valid());
  target.bind();
  MeshLibrary meshes;
  // The first draw builds the program, uploads the meshes and learns the
  // uniforms' locations; the second is a frame like every later one.
  for (int warm = 0; warm < 2; ++warm) {
    const RenderReport report = renderer.draw(c.scene, c.scene.camera, meshes, samples, {kWidth, kHeight}, c.options);
    ASSERT_TRUE(report.problems.empty()) << report.problems.front();
  }
  std::size_t allocations = 0;
  {
    const AllocationCount count;
    const RenderReport report = renderer.draw(c.scene, c.scene.camera, meshes, samples, {kWidth, kHeight}, c.options);
    allocations = count.sinceStart();
  }
  EXPECT_EQ(allocations, 0u);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HotPathTest, ::testing::ValuesIn(hotPathCases()),
                         [](const ::testing::TestParamInfo<HotPathCase>& param) { return param.param.name; });

// A drag draws a large mesh's simplified copy for as long as it lasts; the
// full mesh's GPU copy must still be there when it ends (before, it was
// evicted after 120 such draws and its upload stalled the first frame at rest).
// A mesh that is not drawn at all is still evicted.
TEST(HotPath, AFullMeshOutlastsALongDragOnItsSimplifiedCopy) {
  SceneRenderer& renderer = *sharedRenderer();
  gl::Framebuffer target(kWidth, kHeight);
  ASSERT_TRUE(target.valid());
  target.bind();
  MeshLibrary meshes;
  meshes.enableSimplifiedCopies();
  meshes.setTessellation({600, 300});  // 360 k triangles: over the threshold
  Scene large = builtin("default");
  large.objects.resize(1);
  large.objects[0].mesh = BuiltinMesh::Sphere;
  Scene cube = large;
  cube.objects[0].mesh = BuiltinMesh::Cube;
  const std::filesystem::path noFolder;

  renderer.draw(cube, cube.camera, meshes, noFolder, {kWidth, kHeight});
  renderer.draw(large, large.camera, meshes, noFolder, {kWidth, kHeight});  // at rest: the full mesh
  const std::string cubeKey = meshes.resolve(BuiltinMesh::Cube, noFolder).parts.at(0).key;
  const std::string fullKey = meshes.resolve(BuiltinMesh::Sphere, noFolder).parts.at(0).key;
  ASSERT_TRUE(renderer.holdsMeshCopy(fullKey));
  meshes.copyBuilder().waitForAll();
  meshes.setDetail(MeshDetail::Simplified);  // the drag
  const MeshPart& copy = meshes.resolve(BuiltinMesh::Sphere, noFolder).parts.at(0);
  ASSERT_NE(copy.key, fullKey) << "no simplified copy was built";
  EXPECT_EQ(copy.fullKey, fullKey);
  for (int frame = 0; frame < 300; ++frame) {
    renderer.draw(large, large.camera, meshes, noFolder, {kWidth, kHeight});
  }
  EXPECT_TRUE(renderer.holdsMeshCopy(copy.key));
  EXPECT_TRUE(renderer.holdsMeshCopy(fullKey)) << "the full mesh was evicted during the drag";
  EXPECT_FALSE(renderer.holdsMeshCopy(cubeKey)) << "a mesh unused for 300 draws was kept";
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace lightlab::testing

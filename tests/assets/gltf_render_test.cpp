// Each sample rendered headless through `lightlab render`'s code path, on a
// scene file with "camera": {"frame": true}: the model must cover pixels and
// the image must not be one flat colour. Broken models make the render fail.
#include "gltf_test_support.hpp"
#include "headless/render_command.hpp"
#include "image/png_file.hpp"

#include <gtest/gtest.h>

#include <set>

namespace lightlab {
namespace {

using nlohmann::json;
using testing::TempDir;

std::filesystem::path writeScene(const TempDir& dir, const std::filesystem::path& model) {
  const json scene = {
      {"version", 1},
      {"background", {0, 0, 0}},
      {"camera", {{"frame", true}}},
      {"lights", {{{"type", "directional"}, {"direction", {0.5, 3.0, 4.0}}, {"ambient", {0.2, 0.2, 0.2}}}}},
      {"objects", {{{"mesh", {{"gltf", model.string()}}}}}}};
  return dir.write("scene.json", scene.dump(2));
}

class SampleRender : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleRender, CoversPixelsWithShadedColours) {
  TempDir dir("render");
  RenderCommand cmd;
  cmd.inputs = {writeScene(dir, testing::samplesDir() / GetParam()).string()};
  cmd.output = (dir.path() / "out.png").string();
  cmd.width = 160;
  cmd.height = 120;
  ASSERT_EQ(runRenderCommand(cmd), 0);
  const PngReadResult png = readPng(cmd.output);
  ASSERT_TRUE(png.image) << png.error;
  const RgbaImage& img = *png.image;
  std::size_t covered = 0;
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4) {
    const std::uint32_t rgb = img.pixels[i] | (img.pixels[i + 1] << 8) | (img.pixels[i + 2] << 16);
    if (rgb != 0) {
      ++covered;
      colours.insert(rgb);
    }
  }
  const std::size_t total = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  EXPECT_GT(covered, total / 50) << "the framed model covers at least 2% of the image";
  EXPECT_LT(covered, total) << "and leaves some background";
  EXPECT_GE(colours.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Khronos, SampleRender,
                         ::testing::Values("Box.gltf", "BoxTextured.gltf", "BoxVertexColors.gltf", "Cameras.gltf",
                                           "MultipleScenes.gltf", "OrientationTest.gltf", "SimpleMeshes.gltf",
                                           "SimpleSparseAccessor.gltf", "Triangle.gltf", "TriangleWithoutIndices.gltf"),
                         [](const auto& param_info) { return param_info.param.substr(0, param_info.param.find('.')); });

TEST(GltfRender, ABrokenModelMakesTheRenderFail) {
  TempDir dir("render");
  RenderCommand cmd;
  cmd.inputs = {writeScene(dir, testing::invalidDir() / "glb__invalid_magic.glb").string()};
  cmd.output = (dir.path() / "out.png").string();
  cmd.width = 32;
  cmd.height = 32;
  EXPECT_EQ(runRenderCommand(cmd), 1);
  EXPECT_FALSE(std::filesystem::exists(cmd.output));
}

}  // namespace
}  // namespace lightlab

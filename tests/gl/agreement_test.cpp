// GPU against CPU: every scene is rendered headless through the real shaders
// and computed independently on the CPU from core's equation; interior pixels
// must agree within 3/255 per channel. Deliberately broken shader variants
// must make the same comparison fail, so the test is known to bite.

#include "cpu_reference.hpp"
#include "gl_test_environment.hpp"
#include "row_major_index.hpp"
#include "test_scenes.hpp"

#include "image/png_file.hpp"
#include "render/offscreen_render.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/exponent_match.hpp"
#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace lightlab::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 200;
constexpr int kHeight = 150;
constexpr std::size_t kPixelCount = static_cast<std::size_t>(kWidth) * kHeight;
constexpr int kTolerance = 3;   // per channel, out of 255
constexpr int kEdgeMargin = 2;  // pixels kept away from silhouettes and face edges

struct Comparison {
  int worst = 0;
  int worstX = -1, worstY = -1;
  std::size_t compared = 0;
  std::size_t covered = 0;  // compared pixels that show an object
  std::size_t failing = 0;
};

struct AgreementCase {
  std::string name;
  Scene scene;
};

// Readable names in CTest's list instead of GoogleTest's byte dumps.
void PrintTo(const AgreementCase& c, std::ostream* os) {
  *os << c.name;
}

Scene blinn(Scene s) {
  s.lighting.model = LightingModel::BlinnPhong;
  return s;
}
Scene vertex(Scene s) {
  s.lighting.shading = ShadingMode::Vertex;
  return s;
}

std::vector<AgreementCase> allCases() {
  std::vector<AgreementCase> cases;
  const auto add = [&](std::string name, Scene s) { cases.push_back({std::move(name), std::move(s)}); };

  add("slides_translated_rotated_cube_vertex", *findBuiltinScene("slides-translated-rotated-cube"));
  add("slides_translated_rotated_cube_specular_vertex", *findBuiltinScene("slides-translated-rotated-cube-specular"));
  add("slides_point_lighted_cube_vertex", *findBuiltinScene("slides-point-lighted-cube"));
  {
    Scene s = withSpecularTerm(*findBuiltinScene("slides-point-lighted-cube"));
    s.lighting.shading = ShadingMode::Fragment;
    add("slides_point_lighted_cube_specular_fragment_phong", s);
    add("slides_point_lighted_cube_specular_fragment_blinn", blinn(s));
  }
  add("default_sphere_phong", defaultScene());
  for (float alpha : {1.0f, 10.0f, 100.0f, 1000.0f}) {
    add("sphere_point_phong_shininess_" + std::to_string(static_cast<int>(alpha)),
        base({object(BuiltinMesh::Sphere, {}, alpha)}, {pointLight({2, 3, 4})}));
  }
  add("sphere_point_blinn_shininess_32", blinn(base({object(BuiltinMesh::Sphere)}, {pointLight({2, 3, 4})})));
  add("sphere_point_blinn_matched_32",
      blinn(base({object(BuiltinMesh::Sphere, {}, static_cast<float>(matchedBlinnPhongExponent(32.0)))},
                 {pointLight({2, 3, 4})})));
  const TransformStack scaledAfterRotation = {Rotate{35.0f, {1.0f, 1.0f, 0.0f}}, Scale{{1.8f, 0.5f, 1.0f}}};
  add("cube_nonuniform_scale_after_rotation_phong",
      base({object(BuiltinMesh::Cube, scaledAfterRotation, 16.0f)}, {pointLight({1.5f, 3, 3})}));
  add("cube_nonuniform_scale_after_rotation_blinn",
      blinn(base({object(BuiltinMesh::Cube, scaledAfterRotation, 16.0f)}, {pointLight({1.5f, 3, 3})})));
  add("sphere_nonuniform_scale_after_rotation_phong",
      base({object(BuiltinMesh::Sphere, {Rotate{40.0f, {0, 0, 1}}, Scale{{1.6f, 0.6f, 1.0f}}}, 24.0f)},
           {pointLight({2, 3, 4})}));
  add("plane_point_attenuated",
      base({object(BuiltinMesh::Plane, {Scale{{3, 1, 3}}}, 50.0f)},
           {pointLight({0.3f, 1.2f, 0.5f}, glm::vec3(1), {1.0f, 0.5f, 0.25f})}, {0.0f, 4.0f, 5.0f}));
  add("plane_directional_grazing", base({object(BuiltinMesh::Plane, {Scale{{3, 1, 3}}}, 8.0f)},
                                        {directionalLight({1.0f, 0.15f, -0.3f})}, {0.0f, 4.0f, 5.0f}));
  add("cube_point_and_directional",
      base({object(BuiltinMesh::Cube, {Rotate{20.0f, {0, 1, 0}}})},
           {pointLight({2, 2, 3}, {1.0f, 0.8f, 0.6f}), directionalLight({-1, 1, 0.5f}, {0.3f, 0.4f, 1.0f})}));
  add("sphere_four_coloured_lights",
      base({object(BuiltinMesh::Sphere, {}, 64.0f)},
           {pointLight({3, 0, 3}, {1, 0, 0}), pointLight({-3, 0, 3}, {0, 1, 0}), pointLight({0, 3, 3}, {0, 0, 1}),
            directionalLight({0, -1, 1}, {0.5f, 0.5f, 0.5f})}));
  {
    std::vector<Light> eight;
    for (int i = 0; i < 8; ++i) {
      const float a = static_cast<float>(i) * 0.785398f;
      eight.push_back(
          pointLight({3.0f * std::cos(a), 2.0f, 3.0f * std::sin(a)}, glm::vec3(0.25f), {1.0f, 0.1f, 0.02f}));
    }
    add("torus_eight_attenuated_lights",
        base({object(BuiltinMesh::Torus, {Rotate{30, {1, 0, 0}}, Scale{{1.5f, 1.5f, 1.5f}}})}, eight));
  }
  add("torus_blinn_attenuated", blinn(base({object(BuiltinMesh::Torus, {Scale{{1.5f, 1.5f, 1.5f}}}, 128.0f)},
                                           {pointLight({1, 2, 2}, glm::vec3(1), {0.5f, 0.2f, 0.1f})})));
  add("cube_light_behind_faces_no_highlight",
      base({object(BuiltinMesh::Cube, {}, 4.0f)}, {pointLight({0.0f, 0.0f, -4.0f})}, {3.0f, 2.0f, 4.0f}));
  {
    Scene s = base({object(BuiltinMesh::Sphere, {}, 50.0f)}, {pointLight({2, 3, 4})});
    s.lighting.normalisation = SpecularNormalisation::Energy;
    s.objects[0].material.ks = glm::vec3(0.1f);
    add("sphere_energy_normalised_phong", s);
    add("sphere_energy_normalised_blinn", blinn(s));
  }
  add("sphere_vertex_shaded_phong", vertex(base({object(BuiltinMesh::Sphere, {}, 8.0f)}, {pointLight({2, 3, 4})})));
  add("torus_vertex_shaded_blinn",
      vertex(blinn(base({object(BuiltinMesh::Torus, {Scale{{1.5f, 1.5f, 1.5f}}}, 8.0f)}, {pointLight({2, 3, 4})}))));
  add("cube_on_plane_two_objects", base({object(BuiltinMesh::Plane, {Translate{{0, -1, 0}}, Scale{{3, 1, 3}}}, 10.0f),
                                         object(BuiltinMesh::Cube, {Rotate{30, {0, 1, 0}}, Scale{{0.7f, 0.7f, 0.7f}}})},
                                        {pointLight({2, 3, 2})}, {4.0f, 3.0f, 5.0f}));
  add("mirrored_cube_negative_scale",
      base({object(BuiltinMesh::Cube, {Rotate{25, {0, 1, 0}}, Scale{{-1.0f, 1.0f, 0.8f}}})}, {pointLight({2, 3, 3})}));
  return cases;
}

std::vector<TriangleMesh> meshesOf(const Scene& scene, Tessellation tess) {
  std::vector<TriangleMesh> meshes;
  for (const SceneObject& o : scene.objects) {
    meshes.push_back(makeBuiltinMesh(std::get<BuiltinMesh>(o.mesh), tess));
  }
  return meshes;
}

std::vector<bool> flatFacesOf(const Scene& scene) {
  std::vector<bool> flat;
  for (const SceneObject& o : scene.objects) {
    const BuiltinMesh m = std::get<BuiltinMesh>(o.mesh);
    flat.push_back(m == BuiltinMesh::Cube || m == BuiltinMesh::Plane);
  }
  return flat;
}

Comparison compare(const RgbaImage& gpu, const ReferenceImage& cpu, const std::vector<bool>& mask) {
  Comparison c;
  for (int y = 0; y < cpu.height; ++y) {
    for (int x = 0; x < cpu.width; ++x) {
      const std::size_t i = rowMajorIndex(x, y, cpu.width);
      if (!mask[i]) {
        continue;
      }
      ++c.compared;
      if (cpu.faceId[i] >= 0) {
        ++c.covered;
      }
      int diff = 0;
      for (int ch = 0; ch < 3; ++ch) {
        diff = std::max(diff, std::abs(int(gpu.pixels[i * 4 + ch]) - int(cpu.rgba[i * 4 + ch])));
      }
      if (diff > kTolerance) {
        ++c.failing;
      }
      if (diff > c.worst) {
        c.worst = diff;
        c.worstX = x;
        c.worstY = y;
      }
    }
  }
  return c;
}

// GPU | CPU | |difference| × 16 (masked-out pixels dark red), for a person to look at.
fs::path writeDifferenceImage(const std::string& name, const RgbaImage& gpu, const ReferenceImage& cpu,
                              const std::vector<bool>& mask) {
  RgbaImage out;
  out.width = cpu.width * 3;
  out.height = cpu.height;
  out.pixels.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4, 255);
  for (int y = 0; y < cpu.height; ++y) {
    for (int x = 0; x < cpu.width; ++x) {
      const std::size_t i = rowMajorIndex(x, y, cpu.width);
      for (int ch = 0; ch < 3; ++ch) {
        const int g = gpu.pixels[i * 4 + ch], r = cpu.rgba[i * 4 + ch];
        const auto at = [&](int panel) {
          return rowMajorIndex(panel * cpu.width + x, y, out.width) * 4 + static_cast<std::size_t>(ch);
        };
        out.pixels[at(0)] = static_cast<std::uint8_t>(g);
        out.pixels[at(1)] = static_cast<std::uint8_t>(r);
        out.pixels[at(2)] = mask[i] ? static_cast<std::uint8_t>(std::min(255, std::abs(g - r) * 16))
                                    : static_cast<std::uint8_t>(ch == 0 ? 40 : 0);
      }
    }
  }
  const fs::path folder = fs::current_path() / "agreement-failures";
  fs::create_directories(folder);
  fs::path file = folder / (name + ".png");
  (void)writePngAtomically(file, out, "{}");
  return file;
}

struct Rendered {
  RgbaImage gpu;
  ReferenceImage cpu;
  std::vector<bool> mask;
  Comparison comparison;
};

Rendered renderBoth(SceneRenderer& renderer, const Scene& scene) {
  MeshLibrary meshes;
  std::string error;
  RenderReport report;
  const auto gpu = renderOffscreen(renderer, scene, meshes, ".", kWidth, kHeight, {}, &report, &error);
  EXPECT_TRUE(gpu) << error;
  EXPECT_TRUE(report.problems.empty());
  Rendered r;
  r.gpu = gpu.value_or(RgbaImage{kWidth, kHeight, std::vector<std::uint8_t>(kPixelCount * 4, 0)});
  r.cpu =
      renderReference(scene, scene.camera, meshesOf(scene, meshes.tessellation()), flatFacesOf(scene), kWidth, kHeight);
  r.mask = interiorMask(r.cpu, kEdgeMargin);
  r.comparison = compare(r.gpu, r.cpu, r.mask);
  return r;
}

std::unique_ptr<SceneRenderer> makeRenderer(ShaderFileSource source) {
  std::string error;
  auto renderer = SceneRenderer::create(std::move(source), &error);
  EXPECT_TRUE(renderer) << error;
  return renderer;
}

class Agreement : public ::testing::TestWithParam<AgreementCase> {};

TEST_P(Agreement, GpuMatchesCoreWithin3Of255) {
  SceneRenderer* renderer = sharedRenderer();
  ASSERT_TRUE(renderer);
  const AgreementCase& c = GetParam();
  const int errorsBefore = glDebugErrors();
  const Rendered r = renderBoth(*renderer, c.scene);
  EXPECT_EQ(glDebugErrors(), errorsBefore);
  // The comparison must look at the object, not only at the background.
  EXPECT_GT(r.comparison.covered, kPixelCount / 50) << "object barely visible";
  if (r.comparison.worst > kTolerance) {
    const fs::path file = writeDifferenceImage(c.name, r.gpu, r.cpu, r.mask);
    ADD_FAILURE() << c.name << ": " << r.comparison.failing << " of " << r.comparison.compared
                  << " interior pixels differ by more than " << kTolerance << "/255; worst " << r.comparison.worst
                  << "/255 at (" << r.comparison.worstX << ", " << r.comparison.worstY
                  << "); difference image: " << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Agreement, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<AgreementCase>& param) { return param.param.name; });

TEST(Agreement, CoversAtLeastTwentyScenes) {
  EXPECT_GE(allCases().size(), 20u);
}

// ---- Broken variants: the same comparison must catch each mistake. ----

struct BrokenVariant {
  std::string name;
  std::string file;
  std::string correct;
  std::string broken;
  std::function<Scene()> scene;  // a scene on which the mistake is visible
};

// Writes the shipped shaders to a temporary folder with one substitution,
// failing the test if the text to replace is not there (so a renamed
// variable cannot make the check pass vacuously).
fs::path writeBrokenShaders(const BrokenVariant& v) {
  fs::path folder = fs::temp_directory_path() / ("lightlab-broken-" + v.name + "-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const ShaderFileSource shipped;
  for (const char* name : {"lighting.glsl", "phong.vert", "phong.frag", "flat_color.vert", "flat_color.frag"}) {
    std::string text = shipped.read(name).value_or("");
    if (v.file == name) {
      const std::size_t at = text.find(v.correct);
      EXPECT_NE(at, std::string::npos) << "'" << v.correct << "' not found in " << name;
      if (at != std::string::npos) {
        text.replace(at, v.correct.size(), v.broken);
      }
    }
    std::ofstream(folder / name) << text;
  }
  return folder;
}

void PrintTo(const BrokenVariant& v, std::ostream* os) {
  *os << v.name;
}

class BrokenShader : public ::testing::TestWithParam<BrokenVariant> {};

TEST_P(BrokenShader, AgreementTestDetectsIt) {
  const BrokenVariant& v = GetParam();
  const fs::path folder = writeBrokenShaders(v);
  auto renderer = makeRenderer(ShaderFileSource(folder));
  ASSERT_TRUE(renderer);
  const Rendered r = renderBoth(*renderer, v.scene());
  EXPECT_GT(r.comparison.worst, kTolerance) << "the broken variant '" << v.name << "' went unnoticed";
  EXPECT_GT(r.comparison.failing, 20u);
  fs::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, BrokenShader,
    ::testing::Values(
        BrokenVariant{"model_matrix_for_normals", "phong.vert", "u_NormalMatrix * normal", "mat3(modelMatrix) * normal",
                      [] {
                        return base(
                            {object(BuiltinMesh::Sphere, {Rotate{40.0f, {0, 0, 1}}, Scale{{1.6f, 0.6f, 1.0f}}}, 24.0f)},
                            {pointLight({2, 3, 4})});
                      }},
        BrokenVariant{"phong_blinn_swapped", "lighting.glsl", "LIGHTLAB_LIGHTING_MODEL == LIGHTLAB_MODEL_PHONG",
                      "LIGHTLAB_LIGHTING_MODEL != LIGHTLAB_MODEL_PHONG",
                      [] {
                        return base({object(BuiltinMesh::Sphere, {}, 32.0f)}, {pointLight({2, 3, 4})});
                      }},
        BrokenVariant{"highlight_ignores_n_dot_l", "lighting.glsl", "if (nDotL <= 0.0) return 0.0;", "",
                      [] {
                        // Light behind the sphere, eye near the mirror direction: only n·l ≤ 0 stops a highlight.
                        return base({object(BuiltinMesh::Sphere, {}, 2.0f)}, {pointLight({0.0f, 0.5f, -4.0f})},
                                    {0.5f, 1.0f, 4.0f});
                      }}),
    [](const ::testing::TestParamInfo<BrokenVariant>& param) { return param.param.name; });

// ---- Per-vertex shading: equal at the vertices, different inside large triangles. ----

TEST(VertexShading, EqualsFragmentShadingAtVerticesAndDiffersInsideTriangles) {
  SceneRenderer* renderer = sharedRenderer();
  ASSERT_TRUE(renderer);
  // A coarse sphere has large triangles: Gouraud misses the highlight inside them.
  Scene fragment = base({object(BuiltinMesh::Sphere, {}, 64.0f)}, {pointLight({2, 3, 4})}, {0.0f, 0.0f, 4.5f});
  Scene vert = vertex(fragment);
  MeshLibrary meshes;
  meshes.setTessellation({12, 6});
  std::string error;
  const auto f = renderOffscreen(*renderer, fragment, meshes, ".", kWidth, kHeight, {}, nullptr, &error);
  const auto v = renderOffscreen(*renderer, vert, meshes, ".", kWidth, kHeight, {}, nullptr, &error);
  ASSERT_TRUE(f && v) << error;

  const TriangleMesh sphere = makeSphere({12, 6});
  const Viewport viewport{kWidth, kHeight};
  int verticesCompared = 0;
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    const glm::vec3& p = sphere.positions[i];
    if (glm::dot(p, glm::normalize(fragment.camera.eye - p)) < 0.5f) {
      continue;  // only vertices that face the eye, away from the silhouette
    }
    const glm::vec3 w = project(fragment.camera, viewport, p);
    const int x = static_cast<int>(w.x), y = static_cast<int>(w.y);
    // The pixel whose centre is nearest the vertex: both shadings evaluate the
    // equation almost exactly there.
    const std::size_t at = rowMajorIndex(x, y, kWidth) * 4;
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(f->pixels[at + ch], v->pixels[at + ch], 6) << "vertex " << i << " at (" << x << ", " << y << ")";
    }
    ++verticesCompared;
  }
  EXPECT_GT(verticesCompared, 8);
  int maxDifference = 0;
  for (std::size_t i = 0; i < f->pixels.size(); ++i) {
    maxDifference = std::max(maxDifference, std::abs(int(f->pixels[i]) - int(v->pixels[i])));
  }
  EXPECT_GT(maxDifference, 40) << "per-vertex shading should lose the highlight inside large triangles";
}

}  // namespace
}  // namespace lightlab::testing

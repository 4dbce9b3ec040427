// The teaching tools against the renderer: the vector probe's read-out is the
// pixel drawn, the shininess sweep's highlights shrink with α, the
// normal-matrix switch matters only under non-uniform scale, term isolation
// splits the image into its terms, and the comparison views show what they
// claim. Each check also runs a case where it must fail, so none is vacuous.

#include "gl_test_environment.hpp"
#include "row_major_index.hpp"
#include "test_scenes.hpp"

#include "gl/framebuffer.hpp"
#include "render/comparison_renderer.hpp"
#include "render/offscreen_render.hpp"
#include "render/overlay_renderer.hpp"
#include "render/surface_probe.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/exponent_match.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::testing::teach_tools_tests {
namespace {

constexpr int kWidth = 200;
constexpr int kHeight = 150;

RgbaImage render(const Scene& scene, MeshLibrary& meshes, const RenderOptions& options = {}, int width = kWidth,
                 int height = kHeight) {
  std::string error;
  auto image = renderOffscreen(*sharedRenderer(), scene, meshes, ".", width, height, options, nullptr, &error);
  EXPECT_TRUE(image) << error;
  return image ? *image : RgbaImage{};
}

int channelAt(const RgbaImage& image, int x, int y, int c) {
  return image.pixels[rowMajorIndex(x, y, image.width) * 4 + static_cast<std::size_t>(c)];
}

// ---- The probe's read-out equals the pixel ----------------------------

struct ProbeCase {
  std::string name;
  Scene scene;
  RenderOptions options;
  Tessellation tessellation;
};

void PrintTo(const ProbeCase& c, std::ostream* os) {
  *os << c.name;
}

std::vector<ProbeCase> probeCases() {
  std::vector<ProbeCase> cases;
  cases.push_back({"default_sphere", defaultScene(), {}, {}});
  cases.push_back({"two_lights_torus_attenuated", *findBuiltinScene("two-lights-torus"), {}, {}});
  {
    Scene s = base({object(BuiltinMesh::Cube, {Rotate{35.0f, {1, 1, 0}}, Scale{{1.8f, 0.5f, 1.0f}}}, 16.0f)},
                   {pointLight({1.5f, 3, 3}, glm::vec3(1.0f), {1.0f, 0.2f, 0.05f})});
    s.lighting.model = LightingModel::BlinnPhong;
    cases.push_back({"cube_nonuniform_blinn_attenuated", s, {}, {}});
  }
  cases.push_back({"slides_cube_per_vertex", *findBuiltinScene("slides-point-lighted-cube-specular"), {}, {}});
  {
    Scene s = base({object(BuiltinMesh::Sphere, {}, 64.0f)}, {pointLight({2, 3, 4})}, {0.0f, 0.0f, 4.5f});
    s.lighting.shading = ShadingMode::Vertex;
    cases.push_back({"coarse_sphere_per_vertex", s, {}, {12, 6}});
  }
  {
    Scene s = base({object(BuiltinMesh::Sphere, {Translate{{0.3f, 0, 0}}}, 80.0f)}, {pointLight({2, 3, 4})});
    s.lighting.normalisation = SpecularNormalisation::Energy;
    cases.push_back({"sphere_energy_normalised", s, {}, {}});
  }
  {
    Scene s = base({object(BuiltinMesh::Sphere, {Translate{{0.4f, 0.2f, 0}}, Scale{{1.6f, 0.6f, 1.0f}}}, 24.0f)},
                   {pointLight({2, 3, 4})});
    RenderOptions wrong;
    wrong.normalMode = NormalTransformMode::ModelMatrixW1;
    cases.push_back({"sphere_nonuniform_model_matrix_w1", s, wrong, {}});
  }
  {
    Scene s = *findBuiltinScene("shininess-sweep");
    cases.push_back({"shininess_sweep", s, {}, {}});
  }
  return cases;
}

struct ProbeComparison {
  int points = 0;
  int worst = 0;
  int beyondOne = 0;
};

// Probes pixel centres on a grid and compares the read-out's 8-bit colour
// with the rendered pixel. `probeOptions`/`probeScene` may differ from what
// was rendered, to prove the comparison notices.
ProbeComparison compareProbes(const Scene& rendered, const Scene& probed, const RenderOptions& renderOptions,
                              const RenderOptions& probeOptions, Tessellation tess) {
  MeshLibrary meshes;
  meshes.setTessellation(tess);
  const RgbaImage image = render(rendered, meshes, renderOptions);
  const Viewport viewport{kWidth, kHeight};
  const Camera camera = effectiveCamera(rendered, meshes, ".", viewport.aspect());
  ProbeComparison result;
  for (int y = 3; y < kHeight; y += 6) {
    for (int x = 3; x < kWidth; x += 6) {
      const auto anchor = pickSurface(probed, meshes, ".", camera, viewport,
                                      {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      if (!anchor) {
        continue;
      }
      const auto reading = readProbe(probed, meshes, ".", camera, *anchor, probeOptions);
      if (!reading) {
        continue;
      }
      ++result.points;
      int d = 0;
      for (int c = 0; c < 3; ++c) {
        d = std::max(d, std::abs(int(reading->pixel[static_cast<std::size_t>(c)]) - channelAt(image, x, y, c)));
      }
      result.worst = std::max(result.worst, d);
      result.beyondOne += d > 1 ? 1 : 0;
    }
  }
  return result;
}

class ProbeReadout : public ::testing::TestWithParam<ProbeCase> {};

TEST_P(ProbeReadout, EqualsTheRenderedPixelWithinOneStep) {
  const ProbeCase& c = GetParam();
  const ProbeComparison r = compareProbes(c.scene, c.scene, c.options, c.options, c.tessellation);
  EXPECT_GT(r.points, 40) << "too few probe points landed on the object";
  EXPECT_LE(r.worst, 1) << r.beyondOne << " of " << r.points << " probed pixels differ by more than 1/255";
}

INSTANTIATE_TEST_SUITE_P(Scenes, ProbeReadout, ::testing::ValuesIn(probeCases()),
                         [](const ::testing::TestParamInfo<ProbeCase>& p) { return p.param.name; });

TEST(ProbeReadout, NoticesAReadOutWithTheWrongModelOrNormalMatrix) {
  const Scene phong = base({object(BuiltinMesh::Sphere, {Scale{{1.6f, 0.6f, 1.0f}}}, 24.0f)}, {pointLight({2, 3, 4})});
  Scene blinn = phong;
  blinn.lighting.model = LightingModel::BlinnPhong;
  const ProbeComparison wrongModel = compareProbes(phong, blinn, {}, {}, {});
  EXPECT_GT(wrongModel.beyondOne, 10) << "a Blinn-Phong read-out of a Phong image went unnoticed";
  RenderOptions modelMatrix;
  modelMatrix.normalMode = NormalTransformMode::ModelMatrix;
  const ProbeComparison wrongMatrix = compareProbes(phong, phong, {}, modelMatrix, {});
  EXPECT_GT(wrongMatrix.beyondOne, 10) << "a read-out with M as the normal matrix went unnoticed";
  Scene vertex = phong;
  vertex.lighting.shading = ShadingMode::Vertex;
  const ProbeComparison wrongShading = compareProbes(vertex, phong, {}, {}, {12, 6});
  EXPECT_GT(wrongShading.beyondOne, 10) << "a per-fragment read-out of a per-vertex image went unnoticed";
}

TEST(ProbeReadout, StaysOnTheSameSurfacePointWhenTheObjectMoves) {
  Scene scene = defaultScene();
  MeshLibrary meshes;
  const Viewport viewport{kWidth, kHeight};
  const auto anchor = pickSurface(scene, meshes, ".", scene.camera, viewport, {90.5f, 70.5f});
  ASSERT_TRUE(anchor);
  const auto before = readProbe(scene, meshes, ".", scene.camera, *anchor);
  scene.objects[0].transforms = {Translate{{0.5f, -0.2f, 0.1f}}, Rotate{25.0f, {0, 1, 0}}};
  const auto after = readProbe(scene, meshes, ".", scene.camera, *anchor);
  ASSERT_TRUE(before && after);
  EXPECT_NEAR(glm::distance(before->objectPosition, after->objectPosition), 0.0f, 1e-6f);
  const glm::vec3 expected = glm::vec3(scene.objects[0].modelMatrix() * glm::vec4(before->objectPosition, 1.0f));
  EXPECT_NEAR(glm::distance(after->position, expected), 0.0f, 1e-5f);
  EXPECT_GT(glm::distance(before->position, after->position), 0.1f);
  // The terms add up to the colour, light by light.
  glm::vec3 sum(0.0f);
  for (const ProbeLightTerms& t : after->lights) {
    EXPECT_NEAR(glm::distance(t.total, t.kaLa + t.c.attenuation * (t.kdLdDiffuse + t.ksLsSpecular)), 0.0f, 1e-5f);
    sum += t.total;
  }
  EXPECT_NEAR(glm::distance(sum, after->shading.unclamped), 0.0f, 1e-5f);
}

// The tessellation slider: the old anchor names a triangle of a mesh that is
// gone (readProbe refuses it), and followSurface finds the same point on the
// new mesh, and the original one again on the way back.
TEST(ProbeReadout, FollowsThePointWhenTheMeshIsRetessellated) {
  const Scene scene = defaultScene();
  MeshLibrary meshes;
  const auto anchor = pickSurface(scene, meshes, ".", scene.camera, {kWidth, kHeight}, {100.5f, 75.5f});
  ASSERT_TRUE(anchor);
  const auto before = readProbe(scene, meshes, ".", scene.camera, *anchor);
  ASSERT_TRUE(before);
  EXPECT_EQ(followSurface(scene, meshes, ".", *anchor), anchor) << "an anchor on the current mesh must not move";

  meshes.setTessellation({16, 8});
  EXPECT_FALSE(readProbe(scene, meshes, ".", scene.camera, *anchor));
  const auto coarse = followSurface(scene, meshes, ".", *anchor);
  ASSERT_TRUE(coarse);
  EXPECT_NE(coarse->partKey, anchor->partKey);
  const auto onCoarse = readProbe(scene, meshes, ".", scene.camera, *coarse);
  ASSERT_TRUE(onCoarse);
  // A 16×8 sphere lies within 1 − cos(π/8) ≈ 0.08 of the unit sphere.
  EXPECT_LT(glm::distance(onCoarse->objectPosition, before->objectPosition), 0.08f);
  EXPECT_GT(glm::dot(glm::normalize(onCoarse->normal), glm::normalize(before->normal)), 0.95f);

  meshes.setTessellation({});
  const auto back = followSurface(scene, meshes, ".", *coarse);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->partKey, anchor->partKey);
  EXPECT_EQ(back->triangle, anchor->triangle);
  const auto again = readProbe(scene, meshes, ".", scene.camera, *back);
  ASSERT_TRUE(again);
  EXPECT_LT(glm::distance(again->objectPosition, before->objectPosition), 1e-4f);

  Scene removed = scene;
  removed.objects.clear();
  EXPECT_FALSE(followSurface(removed, meshes, ".", *anchor)) << "a probe on a removed object is dropped";
}

// ---- The shininess sweep ---------------------------------------------

struct Highlight {
  int peak = 0;
  double width = 0.0;  // √(pixels at or above half the peak), in pixels
};

// The red channel of the sweep is the specular term alone (k_a, k_d have no red).
std::vector<Highlight> sweepHighlights(const Scene& scene, int width, int height) {
  MeshLibrary meshes;
  const RgbaImage image = render(scene, meshes, {}, width, height);
  const Viewport viewport{width, height};
  std::vector<Highlight> result;
  for (const SceneObject& o : scene.objects) {
    const glm::vec3 centre(o.modelMatrix() * glm::vec4(0, 0, 0, 1));
    const glm::vec3 c = project(scene.camera, viewport, centre);
    const glm::vec3 edge = project(scene.camera, viewport, centre + glm::vec3(1, 0, 0));
    const int radius = static_cast<int>(std::ceil(std::abs(edge.x - c.x))) - 1;
    Highlight h;
    for (int pass = 0; pass < 2; ++pass) {
      int count = 0;
      for (int y = int(c.y) - radius; y <= int(c.y) + radius; ++y) {
        for (int x = int(c.x) - radius; x <= int(c.x) + radius; ++x) {
          if (x < 0 || y < 0 || x >= width || y >= height || std::hypot(x + 0.5 - c.x, y + 0.5 - c.y) > radius) {
            continue;
          }
          const int red = channelAt(image, x, y, 0);
          if (pass == 0) {
            h.peak = std::max(h.peak, red);
          } else if (2 * red >= h.peak) {
            ++count;
          }
        }
      }
      h.width = std::sqrt(static_cast<double>(count));
    }
    result.push_back(h);
  }
  return result;
}

TEST(ShininessSweep, HighlightWidthShrinksAsAlphaGrows) {
  const Scene scene = *findBuiltinScene("shininess-sweep");
  ASSERT_EQ(scene.objects.size(), std::size(kShininessSweep));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(scene.objects[i].material.shininess, kShininessSweep[i]);
  }
  const auto highlights = sweepHighlights(scene, 1600, 900);
  for (std::size_t i = 0; i < highlights.size(); ++i) {
    SCOPED_TRACE("α = " + std::to_string(kShininessSweep[i]));
    EXPECT_GE(highlights[i].peak, 200) << "no clear highlight";
    if (i > 0) {
      EXPECT_LT(highlights[i].width, highlights[i - 1].width * 0.95) << "the highlight did not shrink";
    }
  }
  EXPECT_GT(highlights.front().width, 20.0 * highlights.back().width);
}

TEST(ShininessSweep, MatchedBlinnPhongRowHasTheSameHighlightSizes) {
  const auto phong = sweepHighlights(*findBuiltinScene("shininess-sweep"), 1600, 900);
  const auto blinn = sweepHighlights(*findBuiltinScene("shininess-sweep-blinn"), 1600, 900);
  ASSERT_EQ(phong.size(), blinn.size());
  for (std::size_t i = 0; i < phong.size(); ++i) {
    SCOPED_TRACE("α = " + std::to_string(kShininessSweep[i]));
    // The match is exact in the coplanar case; elsewhere on the sphere close.
    EXPECT_NEAR(blinn[i].width, phong[i].width, 0.2 * phong[i].width + 1.5);
  }
  // The same exponent in Blinn-Phong is visibly broader: the match matters.
  Scene unmatched = *findBuiltinScene("shininess-sweep");
  unmatched.lighting.model = LightingModel::BlinnPhong;
  const auto broad = sweepHighlights(unmatched, 1600, 900);
  for (std::size_t i = 2; i < phong.size(); ++i) {
    EXPECT_GT(broad[i].width, 1.5 * phong[i].width) << "α = " << kShininessSweep[i];
  }
}

// ---- The normal-matrix switch -----------------------------------------

struct ImageDifference {
  int worst = 0;
  std::size_t differing = 0;  // pixels differing by more than 1/255
};

ImageDifference differenceOf(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference d;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int m = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      m = std::max(m, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    }
    d.worst = std::max(d.worst, m);
    d.differing += m > 1 ? 1 : 0;
  }
  return d;
}

ImageDifference switchEffect(const TransformStack& transforms, NormalTransformMode mode) {
  const Scene scene = base({object(BuiltinMesh::Sphere, transforms, 24.0f)}, {pointLight({2, 3, 4})}, {0, 1, 6});
  MeshLibrary meshes;
  RenderOptions chosen;
  chosen.normalMode = mode;
  return differenceOf(render(scene, meshes), render(scene, meshes, chosen));
}

TEST(NormalMatrixSwitch, ChangesNothingUnderRotationAndUniformScale) {
  const TransformStack uniform = {Rotate{30.0f, {1, 2, 0}}, Scale{{1.4f, 1.4f, 1.4f}}};
  for (auto mode : {NormalTransformMode::ModelMatrix, NormalTransformMode::ModelMatrixW1}) {
    const ImageDifference d = switchEffect(uniform, mode);
    EXPECT_LE(d.differing, 3u) << "mode " << int(mode) << " changed a uniformly scaled sphere (worst " << d.worst
                               << ")";
  }
}

TEST(NormalMatrixSwitch, ChangesTheImageUnderNonUniformScale) {
  const TransformStack squashed = {Rotate{30.0f, {0, 0, 1}}, Scale{{1.6f, 0.6f, 1.0f}}};
  for (auto mode : {NormalTransformMode::ModelMatrix, NormalTransformMode::ModelMatrixW1}) {
    const ImageDifference d = switchEffect(squashed, mode);
    EXPECT_GT(d.worst, 20) << "mode " << int(mode);
    EXPECT_GT(d.differing, 300u) << "mode " << int(mode);
  }
  // Inverse transpose against itself: the comparison itself finds nothing.
  EXPECT_EQ(switchEffect(squashed, NormalTransformMode::InverseTranspose).differing, 0u);
}

TEST(NormalMatrixSwitch, ModelMatrixW1AlsoAddsTheTranslationToNormals) {
  // The third case of Figure 8.15: (n, 1) picks up M's translation column,
  // which breaks shading even without any scale.
  const ImageDifference d = switchEffect({Translate{{0.6f, 0.0f, 0.0f}}}, NormalTransformMode::ModelMatrixW1);
  EXPECT_GT(d.differing, 300u);
  EXPECT_LE(switchEffect({Translate{{0.6f, 0.0f, 0.0f}}}, NormalTransformMode::ModelMatrix).differing, 3u);
}

// ---- Term isolation ---------------------------------------------------

TEST(TermIsolation, AmbientDiffuseAndSpecularAddUpToTheImage) {
  Scene scene = *findBuiltinScene("two-lights-torus");
  MeshLibrary meshes;
  const RgbaImage all = render(scene, meshes);
  RenderOptions o;
  o.terms = TermView::Ambient;
  const RgbaImage ambient = render(scene, meshes, o);
  o.terms = TermView::Diffuse;
  const RgbaImage diffuse = render(scene, meshes, o);
  o.terms = TermView::Specular;
  const RgbaImage specular = render(scene, meshes, o);
  int worst = 0, compared = 0, backgroundOnly = 0;
  for (std::size_t i = 0; i < all.pixels.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      const int sum = ambient.pixels[i + c] + diffuse.pixels[i + c] + specular.pixels[i + c];
      if (ambient.pixels[i + c] == all.pixels[i + c] && diffuse.pixels[i + c] == all.pixels[i + c]) {
        ++backgroundOnly;  // background: every view shows it as is
        continue;
      }
      if (sum >= 250) {
        continue;  // clamped in the full image
      }
      worst = std::max(worst, std::abs(sum - all.pixels[i + c]));
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_LE(worst, 2) << "the terms do not add up to the full image";
  // And each view really isolates: the specular view has no ambient floor.
  EXPECT_NE(differenceOf(ambient, specular).differing, 0u);
}

TEST(TermIsolation, AttenuationHeatMapIsWhiteForUnattenuatedAndDarkerForAttenuatedLight) {
  Scene scene = base({object(BuiltinMesh::Plane, {Scale{{3, 1, 3}}})}, {pointLight({0, 1, 0})}, {0, 5, 4});
  MeshLibrary meshes;
  RenderOptions o;
  o.terms = TermView::Attenuation;
  const RgbaImage flat = render(scene, meshes, o);
  EXPECT_EQ(channelAt(flat, kWidth / 2, kHeight / 2, 0), 255);  // att = 1 everywhere: the ramp's top
  scene.lights[0].attenuation = {0.0f, 0.0f, 1.0f};
  const RgbaImage falling = render(scene, meshes, o);
  // 1/d² : brightest under the light, darker towards the plane's far edge.
  const glm::vec3 under = project(scene.camera, {kWidth, kHeight}, {0, 0, 0});
  const glm::vec3 far = project(scene.camera, {kWidth, kHeight}, {0, 0, -2.5f});
  int sumUnder = 0, sumFar = 0;
  for (int c = 0; c < 3; ++c) {
    sumUnder += channelAt(falling, int(under.x), int(under.y), c);
    sumFar += channelAt(falling, int(far.x), int(far.y), c);
  }
  EXPECT_GT(sumUnder, sumFar + 100);
}

// ---- Split and difference views ---------------------------------------

TEST(ComparisonViews, SplitShowsEachSceneOnItsSide) {
  const Scene phong = defaultScene();
  Scene blinn = phong;
  blinn.lighting.model = LightingModel::BlinnPhong;
  MeshLibrary meshes;
  const RgbaImage left = render(phong, meshes), right = render(blinn, meshes);
  gl::Framebuffer target(kWidth, kHeight);
  ASSERT_TRUE(target.valid());
  target.bind();
  const int split = 93;
  drawSplit(*sharedRenderer(), phong, blinn, phong.camera, meshes, ".", {kWidth, kHeight}, {}, split);
  const std::vector<std::uint8_t> pixels = target.readRgba();
  std::size_t wrongSide = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = rowMajorIndex(x, y, kWidth) * 4;
      const RgbaImage& expected = x < split ? left : right;
      for (std::size_t c = 0; c < 3; ++c) {
        wrongSide += pixels[i + c] != expected.pixels[i + c] ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(wrongSide, 0u);
  EXPECT_GT(differenceOf(left, right).differing, 50u) << "the two sides should differ somewhere";
}

TEST(ComparisonViews, DifferenceViewMeasuresTheLargestDifference) {
  const Scene phong = defaultScene();
  Scene blinn = phong;
  blinn.lighting.model = LightingModel::BlinnPhong;
  MeshLibrary meshes;
  const RgbaImage a = render(phong, meshes), b = render(blinn, meshes);
  const DifferenceMeasure expected = measureDifference(a.pixels, b.pixels, kWidth, kHeight);
  EXPECT_GT(expected.maxDifference, 30);

  std::string error;
  auto difference = DifferenceRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  ASSERT_TRUE(difference) << error;
  gl::Framebuffer target(kWidth, kHeight);
  target.bind();
  difference->draw(*sharedRenderer(), phong, blinn, phong.camera, meshes, ".", {kWidth, kHeight}, {}, 1.0f);
  const DifferenceMeasure measured = difference->measureLast();
  EXPECT_EQ(measured.maxDifference, expected.maxDifference);
  EXPECT_EQ(measured.differing, expected.differing);
  // The heat map: black where equal (background), bright at the maximum.
  const std::vector<std::uint8_t> heat = target.readRgba();
  EXPECT_EQ(heat[0] + heat[1] + heat[2], 0);
  const std::size_t at = rowMajorIndex(expected.x, expected.y, kWidth) * 4;
  EXPECT_GT(heat[at] + heat[at + 1] + heat[at + 2], 150);

  difference->draw(*sharedRenderer(), phong, phong, phong.camera, meshes, ".", {kWidth, kHeight}, {}, 1.0f);
  EXPECT_EQ(difference->measureLast().maxDifference, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// ---- The normal-matrix lesson draws an even, bounded sample ----------------

// However fine the mesh, the lesson draws a few hundred normals: the
// default 64×32 sphere, the finest sphere the Comparisons slider makes
// (128×64), a 256×128 one and a sphere of a million vertices.
TEST(NormalSample, StaysWithinTheBoundWhateverTheTessellation) {
  for (const Tessellation tess :
       {Tessellation{64, 32}, Tessellation{128, 64}, Tessellation{256, 128}, Tessellation{1000, 999}}) {
    const TriangleMesh sphere = makeSphere(tess);
    for (const bool faces : {false, true}) {
      const auto sample = sampleNormals(sphere, kMaxNormalLines, faces);
      EXPECT_LE(sample.size(), kMaxNormalLines) << tess.segments << "×" << tess.rings << (faces ? " faces" : "");
      EXPECT_GE(sample.size(), kMaxNormalLines / 3)
          << tess.segments << "×" << tess.rings << (faces ? " faces" : "") << ": too few to show the field";
    }
  }
  EXPECT_GE(makeSphere(Tessellation{1000, 999}).positions.size(), 1000000u);
  // A mesh with fewer normals than the bound shows them all: the cube's 24.
  EXPECT_EQ(sampleNormals(makeCube(), kMaxNormalLines, false).size(), 24u);
  EXPECT_EQ(sampleNormals(makeCube(), kMaxNormalLines, true).size(), 12u);
}

// The sample is spread over the whole sphere (every one of 8 octants holds
// its share, as by area), is the same on every call (the lines hold still),
// and each point carries the mesh's own unit normal there.
TEST(NormalSample, IsEvenOverTheSurfaceStableAndCarriesTheMeshNormals) {
  const TriangleMesh sphere = makeSphere(Tessellation{256, 128});
  const auto sample = sampleNormals(sphere, kMaxNormalLines, false);
  ASSERT_FALSE(sample.empty());
  int octants[8] = {};
  for (const NormalSample& s : sample) {
    ++octants[(s.position.x > 0 ? 1 : 0) + (s.position.y > 0 ? 2 : 0) + (s.position.z > 0 ? 4 : 0)];
    EXPECT_NEAR(glm::length(s.normal), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(s.normal, glm::normalize(s.position)), 1.0f, 1e-3f) << "not the sphere's normal there";
  }
  const float share = static_cast<float>(sample.size()) / 8.0f;
  for (int o = 0; o < 8; ++o) {
    EXPECT_GT(static_cast<float>(octants[o]), 0.6f * share) << "octant " << o;
    EXPECT_LT(static_cast<float>(octants[o]), 1.4f * share) << "octant " << o;
  }
  // No clumps and no holes: every point's nearest neighbour is about as far
  // as every other's.
  std::vector<float> nearest;
  for (const NormalSample& a : sample) {
    float best = 1e9f;
    for (const NormalSample& b : sample) {
      if (&a != &b) {
        best = std::min(best, glm::length(a.position - b.position));
      }
    }
    nearest.push_back(best);
  }
  std::sort(nearest.begin(), nearest.end());
  const float median = nearest[nearest.size() / 2];
  EXPECT_GT(nearest.front(), 0.25f * median) << "two lines almost on top of each other";
  EXPECT_LT(nearest.back(), 2.5f * median) << "a hole in the sample";
  const auto again = sampleNormals(sphere, kMaxNormalLines, false);
  ASSERT_EQ(again.size(), sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i) {
    EXPECT_EQ(again[i].position, sample[i].position);
  }
}

}  // namespace
}  // namespace lightlab::testing::teach_tools_tests

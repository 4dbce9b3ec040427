// Soak: 20 000 headless frames with the scene changing every frame (sliders
// swept, meshes swapped, lights added and removed, models and shading
// toggled, tessellation changed). Memory must stay flat after warm-up and GL
// must report no error.
//
//   lightlab_soak_test [--frames N] [--verbose]

#include "gl/debug_output.hpp"
#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "headless/egl_context.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <malloc.h>
#include <unistd.h>

namespace {

using namespace lightlab;

// Resident set size in bytes, from /proc/self/statm (pages).
long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// The scene of frame `i`: every control a user can move, moved.
Scene sceneForFrame(int i) {
  Scene s = defaultScene();
  const auto t = static_cast<float>(i);
  const BuiltinMesh meshes[] = {BuiltinMesh::Sphere, BuiltinMesh::Cube, BuiltinMesh::Torus, BuiltinMesh::Plane};
  s.objects[0].mesh = meshes[(i / 7) % 4];
  s.objects[0].material.shininess = std::fmod(t * 3.7f, 2000.0f);
  s.objects[0].material.ks = glm::vec3(0.5f + 0.5f * std::sin(t * 0.01f));
  s.objects[0].transforms = {Rotate{t * 0.5f, {0.0f, 1.0f, 0.2f}},
                             Scale{{1.0f + 0.5f * std::sin(t * 0.003f), 1.0f, 0.8f}}};
  if (i % 3 == 0) {
    s.objects.push_back(s.objects[0]);
    s.objects.back().transforms.insert(s.objects.back().transforms.begin(), Translate{{1.5f, 0.0f, 0.0f}});
  }
  s.lights.clear();
  const int lightCount = 1 + (i / 11) % 8;
  for (int k = 0; k < lightCount; ++k) {
    Light l;
    l.type = (k + i) % 3 == 0 ? LightType::Directional : LightType::Point;
    l.position = {3.0f * std::cos(t * 0.02f + static_cast<float>(k)), 2.0f,
                  3.0f * std::sin(t * 0.02f + static_cast<float>(k))};
    l.direction = l.position;
    l.attenuation = {1.0f, 0.01f * static_cast<float>(k), 0.001f * static_cast<float>(i % 5)};
    s.lights.push_back(l);
  }
  s.lighting.model = (i / 5) % 2 ? LightingModel::BlinnPhong : LightingModel::Phong;
  s.lighting.shading = (i / 13) % 2 ? ShadingMode::Vertex : ShadingMode::Fragment;
  s.lighting.normalisation = (i / 17) % 2 ? SpecularNormalisation::Energy : SpecularNormalisation::None;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 20000;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--verbose") == 0)
      verbose = true;
  }
  std::string error;
  auto context = HeadlessContext::create(&error);
  if (!context) {
    std::cerr << "soak: " << error << "\n";
    return 1;
  }
  int glMessages = 0;
  gl::enableDebugOutput([&](bool isError, const std::string& message) {
    if (isError && glMessages++ < 5) {
      std::cerr << "soak: GL: " << message << "\n";
    }
  });
  auto renderer = SceneRenderer::create(ShaderFileSource(), &error);
  if (!renderer) {
    std::cerr << "soak: " << error << "\n";
    return 1;
  }
  constexpr int kWidth = 96, kHeight = 64;
  gl::Framebuffer target(kWidth, kHeight);
  target.bind();
  MeshLibrary meshes;
  const Tessellation tessellations[] = {{64, 32}, {16, 8}, {128, 64}};
  // llvmpipe compiles a shader variant per state combination, and the cycle
  // of combinations above takes a few thousand frames to visit them all: the
  // first quarter of the run is warm-up, after which memory must be flat.
  const int warmUp = (frames / 4) / 100 * 100;
  // RSS swings by tens of MB from frame to frame (llvmpipe's per-frame bins,
  // meshes rebuilt on each tessellation change), so single samples are
  // compared by their medians: the median RSS of the first third after
  // warm-up against that of the last third. A leak raises the second.
  std::vector<long> samples;  // one per 50 frames after warm-up
  for (int i = 0; i < frames; ++i) {
    // Tessellation changes rebuild meshes, and around each rebuild Mesa's RSS
    // swings by tens of MB, which would drown a leak of a few MB: they run
    // through the warm-up (so their code paths and evictions are soaked too)
    // and the measured part keeps the last one.
    if (i % 500 == 0 && i < warmUp) {
      meshes.setTessellation(tessellations[(i / 500) % 3]);
    }
    const Scene scene = sceneForFrame(i);
    RenderOptions options;
    options.drawLightMarkers = i % 2 == 0;
    options.normalMode = static_cast<NormalTransformMode>((i / 19) % 3);
    const RenderReport report = renderer->draw(scene, scene.camera, meshes, ".", Viewport{kWidth, kHeight}, options);
    if (!report.problems.empty()) {
      std::cerr << "soak: frame " << i << ": " << report.problems.front() << "\n";
      return 1;
    }
    if (i % 50 == 0 && i >= warmUp) {
      glFinish();
      // Give freed heap pages back first, so the figure shows what is held.
      malloc_trim(0);
      samples.push_back(residentBytes());
      if (verbose && i % 2000 == 0) {
        std::printf("soak: frame %d RSS %.1f MB\n", i, static_cast<double>(samples.back()) / 1048576.0);
      }
    }
  }
  glFinish();
  const GLenum glError = glGetError();
  const std::size_t third = samples.size() / 3;
  if (third == 0) {
    std::cerr << "soak: too few frames to compare memory (need more than " << warmUp + 150 << ")\n";
    return 1;
  }
  const auto median = [](std::vector<long> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const long earlyPeak = median({samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(third)});
  const long latePeak = median({samples.end() - static_cast<std::ptrdiff_t>(third), samples.end()});
  const double growthMb = static_cast<double>(latePeak - earlyPeak) / (1024.0 * 1024.0);
  std::printf("soak: %d frames, median RSS early %.1f MB, late %.1f MB (growth %.2f MB), GL errors %d\n", frames,
              static_cast<double>(earlyPeak) / 1048576.0, static_cast<double>(latePeak) / 1048576.0, growthMb,
              glMessages + (glError != GL_NO_ERROR));
  bool ok = true;
  if (growthMb >= 5.0) {
    std::fprintf(stderr, "soak: memory grew by %.2f MB after warm-up (limit 5 MB)\n", growthMb);
    ok = false;
  }
  if (glMessages > 0 || glError != GL_NO_ERROR) {
    std::fprintf(stderr, "soak: GL reported errors\n");
    ok = false;
  }
  return ok ? 0 : 1;
}

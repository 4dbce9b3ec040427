// Frame time, headless at 1280×720, three programs on the same geometry in
// the same run: LightLab's lighting program (the one the viewer and
// `lightlab render` use, specialised for the scene), a minimal shader of the
// same equation written for the measurement (bench/shaders/minimal.*: one
// constant-bound loop over the lights, no term mask, no light-type or model
// branches), and a pass-through shader (position only, constant colour).
// lighting / minimal is what LightLab pays over the equation itself;
// lighting / pass-through what the equation costs over the rasteriser's floor.
// The three take turns in rounds and each figure is the median frame, so the
// ratios hold on a shared machine.
//
//   lightlab_frame_time_bench [--frames N] [--json FILE] [--only NAME]
//
// LIGHTLAB_SHADER_DIR=folder runs the lighting program from other shader
// files (experiments).

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "headless/egl_context.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace lightlab;

struct Geometry {
  std::string name;
  BuiltinMesh mesh;
  Tessellation tessellation;
  std::size_t triangles;
};

struct Row {
  std::string geometry;
  int lights;
  double lightingMs;
  double minimalMs;
  double passThroughMs;
};

Scene sceneWith(BuiltinMesh mesh, int lightCount) {
  Scene s = defaultScene();
  s.objects[0].mesh = mesh;
  s.camera.eye = {2.0f, 2.0f, 4.0f};
  s.lights.clear();
  for (int i = 0; i < lightCount; ++i) {
    // Four lights to a row, rows stepping back from the camera.
    const int column = i % 4, row = i / 4;
    Light l;
    l.position = {4.0f * static_cast<float>(column) - 6.0f, 3.0f, 4.0f - 2.0f * static_cast<float>(row)};
    l.ambient = glm::vec3(0.02f);
    l.attenuation = {1.0f, 0.02f, 0.01f};
    s.lights.push_back(l);
  }
  return s;
}

void drawFrames(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes, int frames) {
  for (int i = 0; i < frames; ++i) {
    renderer.draw(scene, scene.camera, meshes, ".", Viewport{1280, 720});
    glFinish();  // llvmpipe renders asynchronously; count each frame's full cost
  }
}

// Milliseconds a frame for each of `renderers` on `scene`: the renderers
// take turns in kRounds rounds, each drawing one untimed frame (its own
// buffers and program back in the caches) and then its share of `frames`
// timed one by one; each figure is the median of its timed frames, so that a
// change of load on a shared machine falls on all of them alike rather than
// on whichever ran then.
constexpr int kRounds = 6;
std::vector<double> msPerFrame(const std::vector<SceneRenderer*>& renderers, const Scene& scene, MeshLibrary& meshes,
                               int frames) {
  for (SceneRenderer* r : renderers) {
    drawFrames(*r, scene, meshes, 3);  // warm-up: uploads, the variant's program, caches
  }
  const int perRound = std::max(1, frames / kRounds);
  std::vector<std::vector<double>> rounds(renderers.size());
  for (int round = 0; round < kRounds; ++round) {
    for (std::size_t k = 0; k < renderers.size(); ++k) {
      drawFrames(*renderers[k], scene, meshes, 1);
      for (int frame = 0; frame < perRound; ++frame) {
        const auto start = std::chrono::steady_clock::now();
        drawFrames(*renderers[k], scene, meshes, 1);
        const auto end = std::chrono::steady_clock::now();
        rounds[k].push_back(std::chrono::duration<double, std::milli>(end - start).count());
      }
    }
  }
  std::vector<double> medians;
  for (std::vector<double>& r : rounds) {
    std::sort(r.begin(), r.end());
    medians.push_back((r[r.size() / 2 - 1] + r[r.size() / 2]) / 2.0);
  }
  return medians;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  std::string jsonPath = "frame_time.json";
  std::string only;  // run only geometries whose name contains this
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc)
      jsonPath = argv[++i];
    else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc)
      only = argv[++i];
  }
  std::string error;
  auto context = HeadlessContext::create(&error);
  if (!context) {
    std::cerr << error << "\n";
    return 1;
  }
  // The minimal shader is bench-only text beside this file, not in shaders/.
  const std::filesystem::path benchShaders = std::filesystem::path(__FILE__).parent_path() / "shaders";
  auto lighting = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  auto minimal = SceneRenderer::create(ShaderFileSource(benchShaders), &error);
  auto passThrough = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  if (!lighting || !minimal || !passThrough || !minimal->useProgramFiles("minimal.vert", "minimal.frag", &error) ||
      !passThrough->useProgramFiles("passthrough.vert", "passthrough.frag", &error)) {
    std::cerr << error << "\n";
    return 1;
  }
  gl::Framebuffer target(1280, 720);
  target.bind();

  const std::vector<Geometry> geometries = {
      {"cube", BuiltinMesh::Cube, {}, 12},
      {"sphere 256x128", BuiltinMesh::Sphere, {256, 128}, 0},
      {"sphere 1M triangles", BuiltinMesh::Sphere, {1000, 500}, 0},
  };
  std::vector<Row> rows;
  std::cout << context->description() << ", " << frames << " frames at 1280x720\n\n";
  std::printf("%-22s %10s %7s %12s %11s %16s %17s %15s\n", "geometry", "triangles", "lights", "lighting ms",
              "minimal ms", "pass-through ms", "lighting/minimal", "lighting/pass");
  for (const Geometry& g : geometries) {
    if (!only.empty() && g.name.find(only) == std::string::npos) {
      continue;
    }
    MeshLibrary meshes;
    meshes.setTessellation(g.tessellation);
    const std::size_t triangles = makeBuiltinMesh(g.mesh, g.tessellation).triangleCount();
    for (int lights : {1, 8}) {
      const Scene scene = sceneWith(g.mesh, lights);
      const std::vector<double> ms =
          msPerFrame({lighting.get(), minimal.get(), passThrough.get()}, scene, meshes, frames);
      const double lit = ms[0], least = ms[1], flat = ms[2];
      rows.push_back({g.name, lights, lit, least, flat});
      std::printf("%-22s %10zu %7d %12.3f %11.3f %16.3f %17.2f %15.2f\n", g.name.c_str(), triangles, lights, lit, least,
                  flat, lit / least, lit / flat);
      std::fflush(stdout);
    }
  }
  std::ofstream json(jsonPath);
  json << "{\n  \"renderer\": \"" << context->description() << "\",\n  \"frames\": " << frames
       << ",\n  \"width\": 1280,\n  \"height\": 720,\n  \"results\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    json << R"(    {"geometry": ")" << r.geometry << R"(", "lights": )" << r.lights << R"(, "lighting_ms": )"
         << r.lightingMs << R"(, "minimal_ms": )" << r.minimalMs << R"(, "passthrough_ms": )" << r.passThroughMs
         << R"(, "ratio": )" << r.lightingMs / r.passThroughMs << R"(, "ratio_to_minimal": )"
         << r.lightingMs / r.minimalMs << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  json << "  ]\n}\n";
  std::cout << "\nwritten " << jsonPath << "\n";
  return 0;
}

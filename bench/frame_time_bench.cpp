// Frame time, headless at 1280×720: the full lighting shader against a
// pass-through shader (position only, constant colour) on the same geometry,
// in the same run. The ratio lighting / pass-through is what our equation
// costs over the floor that the rasteriser sets.
//
//   lightlab_frame_time_bench [--frames N] [--json FILE] [--only NAME]
//
// LIGHTLAB_SHADER_DIR=folder runs it on other shader files (experiments).

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "headless/egl_context.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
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

double msPerFrame(SceneRenderer& renderer, const Scene& scene, MeshLibrary& meshes, int frames) {
  const Viewport viewport{1280, 720};
  for (int i = 0; i < 5; ++i) {  // warm-up: uploads, shader variants, caches
    renderer.draw(scene, scene.camera, meshes, ".", viewport);
  }
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    renderer.draw(scene, scene.camera, meshes, ".", viewport);
    glFinish();  // llvmpipe renders asynchronously; count each frame's full cost
  }
  const auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(end - start).count() / frames;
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
  auto lighting = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  auto passThrough = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &error);
  if (!lighting || !passThrough || !passThrough->useProgramFiles("passthrough.vert", "passthrough.frag", &error)) {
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
  std::printf("%-22s %10s %7s %14s %16s %8s\n", "geometry", "triangles", "lights", "lighting ms", "pass-through ms",
              "ratio");
  for (const Geometry& g : geometries) {
    if (!only.empty() && g.name.find(only) == std::string::npos) {
      continue;
    }
    MeshLibrary meshes;
    meshes.setTessellation(g.tessellation);
    const std::size_t triangles = makeBuiltinMesh(g.mesh, g.tessellation).triangleCount();
    for (int lights : {1, 8}) {
      const Scene scene = sceneWith(g.mesh, lights);
      const double lit = msPerFrame(*lighting, scene, meshes, frames);
      const double flat = msPerFrame(*passThrough, scene, meshes, frames);
      rows.push_back({g.name, lights, lit, flat});
      std::printf("%-22s %10zu %7d %14.3f %16.3f %8.2f\n", g.name.c_str(), triangles, lights, lit, flat, lit / flat);
      std::fflush(stdout);
    }
  }
  std::ofstream json(jsonPath);
  json << "{\n  \"renderer\": \"" << context->description() << "\",\n  \"frames\": " << frames
       << ",\n  \"width\": 1280,\n  \"height\": 720,\n  \"results\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    json << R"(    {"geometry": ")" << r.geometry << R"(", "lights": )" << r.lights << R"(, "lighting_ms": )"
         << r.lightingMs << R"(, "passthrough_ms": )" << r.passThroughMs << R"(, "ratio": )"
         << r.lightingMs / r.passThroughMs << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  json << "  ]\n}\n";
  std::cout << "\nwritten " << jsonPath << "\n";
  return 0;
}

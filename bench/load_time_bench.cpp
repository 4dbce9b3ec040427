// glTF load time: a generated 1-million-triangle .glb and the Khronos
// samples, from the file on disk to the first frame drawn headless (load +
// validation + upload + one 1280×720 frame), best of several runs.
//
//   lightlab_load_time_bench [--samples DIR] [--runs N] [--json FILE]
//   lightlab_load_time_bench --write-glb FILE   (only writes the 1M-triangle
//     .glb, for bench/viewer_frames.py's orbit rows; needs no GL)

#include "assets/gltf_loader.hpp"
#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "headless/egl_context.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/mesh.hpp"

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
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void append(std::vector<std::uint8_t>& out, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + size);
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  append(out, &v, 4);
}

// A .glb of `mesh`: one buffer with positions, normals and 32-bit indices.
void writeGlb(const fs::path& path, const TriangleMesh& mesh) {
  std::vector<std::uint8_t> bin;
  append(bin, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  append(bin, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
  append(bin, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  const std::size_t vbytes = mesh.positions.size() * sizeof(glm::vec3);
  const Aabb box = mesh.bounds();
  char json[2048];
  std::snprintf(
      json, sizeof json,
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2}]}],)"
      R"("buffers":[{"byteLength":%zu}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":%zu},{"buffer":0,"byteOffset":%zu,"byteLength":%zu},)"
      R"({"buffer":0,"byteOffset":%zu,"byteLength":%zu}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":%zu,"type":"VEC3","min":[%g,%g,%g],"max":[%g,%g,%g]},)"
      R"({"bufferView":1,"componentType":5126,"count":%zu,"type":"VEC3"},)"
      R"({"bufferView":2,"componentType":5125,"count":%zu,"type":"SCALAR"}]})",
      bin.size(), vbytes, vbytes, vbytes, 2 * vbytes, mesh.indices.size() * 4, mesh.positions.size(),
      static_cast<double>(box.min.x), static_cast<double>(box.min.y), static_cast<double>(box.min.z),
      static_cast<double>(box.max.x), static_cast<double>(box.max.y), static_cast<double>(box.max.z),
      mesh.normals.size(), mesh.indices.size());
  std::string text(json);
  while (text.size() % 4)
    text += ' ';
  while (bin.size() % 4)
    bin.push_back(0);
  std::vector<std::uint8_t> glb;
  appendU32(glb, 0x46546C67);  // "glTF"
  appendU32(glb, 2);
  appendU32(glb, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  appendU32(glb, static_cast<std::uint32_t>(text.size()));
  appendU32(glb, 0x4E4F534A);  // "JSON"
  append(glb, text.data(), text.size());
  appendU32(glb, static_cast<std::uint32_t>(bin.size()));
  appendU32(glb, 0x004E4942);  // "BIN\0"
  append(glb, bin.data(), bin.size());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(glb.data()), static_cast<std::streamsize>(glb.size()));
}

struct Timing {
  std::string name;
  std::size_t triangles = 0;
  double loadMs = 1e30;
  double firstFrameMs = 1e30;
};

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  fs::path samples = fs::path(LIGHTLAB_SOURCE_DIR) / "tests/data/gltf-samples";
  int runs = 5;
  std::string jsonPath = "load_time.json";
  std::string writeOnly;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc)
      samples = argv[++i];
    else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc)
      jsonPath = argv[++i];
    else if (std::strcmp(argv[i], "--write-glb") == 0 && i + 1 < argc)
      writeOnly = argv[++i];
  }
  if (!writeOnly.empty()) {
    writeGlb(writeOnly, makeSphere({1000, 500}));
    return 0;
  }
  std::string error;
  auto context = HeadlessContext::create(&error);
  if (!context) {
    std::cerr << error << "\n";
    return 1;
  }
  const fs::path folder = fs::temp_directory_path() / "lightlab-load-bench";
  fs::create_directories(folder);
  const fs::path big = folder / "sphere-1M.glb";
  const TriangleMesh sphere = makeSphere({1000, 500});
  writeGlb(big, sphere);

  std::vector<fs::path> files{big};
  for (const auto& entry : fs::directory_iterator(samples)) {
    if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb")
      files.push_back(entry.path());
  }
  std::sort(files.begin() + 1, files.end());

  auto renderer = SceneRenderer::create(ShaderFileSource(), &error);
  gl::Framebuffer target(1280, 720);
  target.bind();
  std::vector<Timing> timings;
  for (const fs::path& file : files) {
    Timing t;
    t.name = file.filename().string();
    for (int r = 0; r < runs; ++r) {
      const auto start = Clock::now();
      const GltfLoadResult loaded = loadGltf(file);
      t.loadMs = std::min(t.loadMs, msSince(start));
      if (!loaded.ok()) {
        std::cerr << loaded.error << "\n";
        return 1;
      }
      t.triangles = 0;
      for (const auto& mesh : loaded.model->meshes)
        t.triangles += mesh.mesh.indices.size() / 3;
      // Load to first frame: the path the viewer takes when a file is opened.
      const auto frameStart = Clock::now();
      MeshLibrary meshes;
      Scene scene = defaultScene();
      scene.objects[0].mesh = GltfMeshRef{file.string()};
      scene.camera.frame = true;
      const Camera camera = effectiveCamera(scene, meshes, "/", 1280.0f / 720.0f);
      renderer->draw(scene, camera, meshes, "/", Viewport{1280, 720});
      glFinish();
      t.firstFrameMs = std::min(t.firstFrameMs, msSince(frameStart));
    }
    timings.push_back(t);
  }
  std::printf("%-28s %10s %10s %16s\n", "file", "triangles", "load ms", "to first frame ms");
  std::ofstream json(jsonPath);
  json << "{\n  \"runs\": " << runs << ",\n  \"results\": [\n";
  for (std::size_t i = 0; i < timings.size(); ++i) {
    const Timing& t = timings[i];
    std::printf("%-28s %10zu %10.2f %16.2f\n", t.name.c_str(), t.triangles, t.loadMs, t.firstFrameMs);
    json << R"(    {"file": ")" << t.name << R"(", "triangles": )" << t.triangles << R"(, "load_ms": )" << t.loadMs
         << R"(, "first_frame_ms": )" << t.firstFrameMs << "}" << (i + 1 < timings.size() ? "," : "") << "\n";
  }
  json << "  ]\n}\n";
  fs::remove_all(folder);
  std::cout << "(load: best of " << runs
            << " runs of loadGltf; first frame: load again through MeshLibrary, upload, draw, glFinish)\n";
  return 0;
}

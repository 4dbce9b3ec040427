// The browser tests' CPU reference: core's equation for every pixel of a
// scene file, as tests/gl computes it, plus the mask of the pixels where the
// page's canvas must agree with it. No GL: the page is what draws.
//
//   lightlab_cpu_reference_render SCENE.json WIDTH HEIGHT OUT_PREFIX
//
// writes OUT_PREFIX-reference.png (the expected view) and OUT_PREFIX-mask.png
// (white: compared; black: within 2 pixels of a silhouette, a face edge or a
// depth step, or where the viewer draws a light marker, which the reference
// does not have).
// glTF models (for the pages `lightlab export-webgl` writes) are loaded as the
// viewer loads them, their nodes' matrices applied to the vertices here.

#include "cpu_reference.hpp"
#include "image/png_file.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/camera.hpp"
#include "lightlab/scene_json.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

namespace {

using namespace lightlab;

constexpr int kEdgeMargin = 2;  // as tests/gl: pixels kept away from silhouettes and face edges

// Clears the mask within kEdgeMargin of a depth discontinuity inside one
// smooth object (a torus's tube in front of its far side, where faceId does
// not change), and around a pixel whose ray slipped between two triangles
// onto a surface behind: there the page's rasteriser and the ray cast may
// pick different surfaces for a pixel centre on the edge.
void maskOutDepthEdges(const testing::ReferenceImage& reference, std::vector<bool>& mask) {
  const int w = reference.width, h = reference.height;
  const auto at = [&](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  };
  std::vector<bool> edge(mask.size(), false);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float t = reference.depth[at(x, y)];
      if (!std::isfinite(t)) {
        continue;
      }
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, {x, y + 1}}) {
        if (nx < w && ny < h) {
          const float u = reference.depth[at(nx, ny)];
          if (std::isfinite(u) && std::abs(u - t) > 0.02f * std::min(u, t)) {
            edge[at(x, y)] = edge[at(nx, ny)] = true;
          }
        }
      }
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!edge[at(x, y)]) {
        continue;
      }
      for (int dy = -kEdgeMargin; dy <= kEdgeMargin; ++dy) {
        for (int dx = -kEdgeMargin; dx <= kEdgeMargin; ++dx) {
          if (x + dx >= 0 && x + dx < w && y + dy >= 0 && y + dy < h) {
            mask[at(x + dx, y + dy)] = false;
          }
        }
      }
    }
  }
}

// Clears the mask around the marker the viewer draws for each light (a small
// sphere; for directional lights also a segment towards the target).
void maskOutLightMarkers(const Scene& scene, const Camera& camera, int width, int height, std::vector<bool>& mask) {
  const Viewport vp{width, height};
  const float pixelsPerUnitAtDepth1 = static_cast<float>(height) * 0.5f / std::tan(glm::radians(camera.fovyDeg) * 0.5f);
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const auto clearDisc = [&](glm::vec2 c, float r) {
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(c.x + r)));
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(c.y + r)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 d = glm::vec2(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) - c;
        if (glm::dot(d, d) <= r * r) {
          mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = false;
        }
      }
    }
  };
  const float slack = static_cast<float>(kEdgeMargin) + 2.0f;
  for (const Light& light : scene.lights) {
    const LightMarker marker = lightMarkerFor(light, camera);
    const float depth = glm::dot(marker.position - camera.eye, forward);
    if (depth <= 0.0f) {
      continue;  // behind the eye: not drawn
    }
    const glm::vec3 at = project(camera, vp, marker.position);
    const float radius = marker.radius / depth * pixelsPerUnitAtDepth1;
    clearDisc({at.x, at.y}, radius + slack);
    if (light.type != LightType::Point) {
      const glm::vec3 end = marker.position + (camera.target - marker.position) * 0.35f;
      const glm::vec3 to = project(camera, vp, end);
      for (int step = 0; step <= 200; ++step) {
        const float t = static_cast<float>(step) / 200.0f;
        clearDisc({at.x + (to.x - at.x) * t, at.y + (to.y - at.y) * t}, slack);
      }
    }
  }
}

// A glTF model's parts as one mesh: each vertex through its node's matrix L,
// each normal through transpose(inverse(L)), made unit.
TriangleMesh modelInObjectSpace(const ResolvedMesh& model) {
  TriangleMesh out;
  for (const MeshPart& part : model.parts) {
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(part.local)));
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    for (std::size_t v = 0; v < part.mesh->positions.size(); ++v) {
      out.positions.emplace_back(part.local * glm::vec4(part.mesh->positions[v], 1.0f));
      out.normals.push_back(glm::normalize(normalMatrix * part.mesh->normals[v]));
    }
    for (const std::uint32_t i : part.mesh->indices) {
      out.indices.push_back(first + i);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: " << argv[0] << " SCENE.json WIDTH HEIGHT OUT_PREFIX\n";
    return 2;
  }
  const int width = std::atoi(argv[2]);
  const int height = std::atoi(argv[3]);
  if (width < 1 || height < 1 || width > 4096 || height > 4096) {
    std::cerr << "width and height must be 1 to 4096\n";
    return 2;
  }
  const std::string prefix = argv[4];
  SceneParseResult parsed = loadSceneFile(argv[1]);
  if (!parsed.ok()) {
    std::cerr << parsed.describe() << "\n";
    return 1;
  }
  const Scene& scene = *parsed.scene;

  MeshLibrary library;
  std::vector<TriangleMesh> meshes;
  std::vector<bool> flatFaces;
  const std::filesystem::path base = std::filesystem::path(argv[1]).parent_path();
  for (const SceneObject& o : scene.objects) {
    if (const auto* builtin = std::get_if<BuiltinMesh>(&o.mesh)) {
      meshes.push_back(makeBuiltinMesh(*builtin, library.tessellation()));
      flatFaces.push_back(*builtin == BuiltinMesh::Cube || *builtin == BuiltinMesh::Plane);
      continue;
    }
    const ResolvedMesh& model = library.resolve(o.mesh, base);
    if (!model.error.empty()) {
      std::cerr << argv[1] << ": " << model.error << "\n";
      return 1;
    }
    meshes.push_back(modelInObjectSpace(model));
    flatFaces.push_back(true);  // the samples are boxes: each face two triangles
  }
  const Camera camera = effectiveCamera(scene, library, base, static_cast<float>(width) / static_cast<float>(height));

  const testing::ReferenceImage reference = testing::renderReference(scene, camera, meshes, flatFaces, width, height);
  std::vector<bool> mask = testing::interiorMask(reference, kEdgeMargin);
  maskOutDepthEdges(reference, mask);
  maskOutLightMarkers(scene, camera, width, height, mask);

  RgbaImage image{width, height, reference.rgba};
  RgbaImage maskImage{width, height, std::vector<std::uint8_t>(reference.rgba.size(), 255)};
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const std::uint8_t v = mask[i] ? 255 : 0;
    maskImage.pixels[i * 4 + 0] = maskImage.pixels[i * 4 + 1] = maskImage.pixels[i * 4 + 2] = v;
  }
  // Stamped with the scene, as every LightLab PNG is.
  const std::string json = sceneToJson(scene);
  for (const auto& [file, img] : {std::pair{prefix + "-reference.png", &image}, {prefix + "-mask.png", &maskImage}}) {
    if (auto problem = writePngAtomically(file, *img, json)) {
      std::cerr << *problem << "\n";
      return 1;
    }
  }
  return 0;
}

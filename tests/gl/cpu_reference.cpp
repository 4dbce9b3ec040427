#include "cpu_reference.hpp"
#include "row_major_index.hpp"

#include "lightlab/raycast.hpp"
#include "lightlab/shading.hpp"
#include "lightlab/transform.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab::testing {

namespace {

// Triangles binned by their screen-space bounding boxes, so each pixel tests
// only the few triangles that can cover it.
class ScreenBins {
 public:
  static constexpr int kCell = 8;
  ScreenBins(int width, int height) : m_cols((width + kCell - 1) / kCell), m_rows((height + kCell - 1) / kCell) {
    m_cells.resize(static_cast<std::size_t>(m_cols) * static_cast<std::size_t>(m_rows));
  }
  void add(std::uint32_t triangle, glm::vec2 lo, glm::vec2 hi) {
    const int x0 = std::clamp(static_cast<int>(std::floor(lo.x)) / kCell - 1, 0, m_cols - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor(hi.x)) / kCell + 1, 0, m_cols - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(lo.y)) / kCell - 1, 0, m_rows - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor(hi.y)) / kCell + 1, 0, m_rows - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        m_cells[rowMajorIndex(x, y, m_cols)].push_back(triangle);
      }
    }
  }
  const std::vector<std::uint32_t>& at(int px, int py) const {
    return m_cells[rowMajorIndex(px / kCell, py / kCell, m_cols)];
  }

 private:
  int m_cols, m_rows;
  std::vector<std::vector<std::uint32_t>> m_cells;
};

struct PreparedObject {
  const TriangleMesh* mesh;
  glm::mat4 model;
  glm::mat4 inverse;
  NormalMatrix normal;
  ShadingInputs inputs;
  ScreenBins bins;
  bool flat;
};

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Camera& camera, const std::vector<TriangleMesh>& meshes,
                               const std::vector<bool>& flatFaces, int width, int height) {
  const Viewport viewport{width, height};
  std::vector<PreparedObject> objects;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const glm::mat4 model = scene.objects[i].modelMatrix();
    PreparedObject o{&meshes[i],
                     model,
                     *inverseOf(model),
                     *normalMatrixOf(model),
                     shadingInputsFor(scene, scene.objects[i]),
                     ScreenBins(width, height),
                     flatFaces[i]};
    o.inputs.eye = camera.eye;
    const TriangleMesh& mesh = meshes[i];
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
      glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
      bool behind = false;
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 world(model *
                              glm::vec4(mesh.positions[mesh.indices[3 * t + static_cast<std::uint32_t>(k)]], 1.0f));
        const glm::vec3 w = project(camera, viewport, world);
        behind = behind || !std::isfinite(w.x) || w.z < 0.0f;
        lo = glm::min(lo, glm::vec2(w));
        hi = glm::max(hi, glm::vec2(w));
      }
      if (behind) {
        lo = glm::vec2(0.0f);
        hi = glm::vec2(static_cast<float>(width), static_cast<float>(height));
      }
      o.bins.add(t, lo, hi);
    }
    objects.push_back(std::move(o));
  }

  ReferenceImage image;
  image.width = width;
  image.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.rgba.assign(pixels * 4, 255);
  image.faceId.assign(pixels, -1);
  image.depth.assign(pixels, std::numeric_limits<float>::infinity());
  for (int py = 0; py < height; ++py) {
    for (int px = 0; px < width; ++px) {
      const Ray ray = rayThroughPixel(camera, viewport, {static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f});
      float bestT = std::numeric_limits<float>::max();
      int bestObject = -1;
      MeshHit best;
      for (std::size_t oi = 0; oi < objects.size(); ++oi) {
        const PreparedObject& o = objects[oi];
        const auto& tris = o.bins.at(px, py);
        if (tris.empty()) {
          continue;
        }
        if (auto hit = intersect(ray, *o.mesh, o.inverse, tris); hit && hit->t < bestT) {
          bestT = hit->t;
          bestObject = static_cast<int>(oi);
          best = *hit;
        }
      }
      const std::size_t pixel = rowMajorIndex(px, py, width);
      glm::vec3 colour = scene.background;
      if (bestObject >= 0) {
        const PreparedObject& o = objects[static_cast<std::size_t>(bestObject)];
        if (scene.lighting.shading == ShadingMode::Fragment) {
          const glm::vec3 p(o.model * glm::vec4(best.objectPosition, 1.0f));
          colour = shadeColour(o.inputs, p, o.normal.apply(best.objectNormal));
        } else {
          // Gouraud: the unclamped colour at each vertex, interpolated, then clamped.
          glm::vec3 sum(0.0f);
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = o.mesh->indices[3 * best.triangle + static_cast<std::uint32_t>(k)];
            const glm::vec3 p(o.model * glm::vec4(o.mesh->positions[v], 1.0f));
            sum += best.barycentric[k] * shade(o.inputs, p, o.normal.apply(o.mesh->normals[v])).unclamped;
          }
          colour = glm::clamp(sum, 0.0f, 1.0f);
        }
        image.faceId[pixel] = bestObject * 100000 + (o.flat ? static_cast<int>(best.triangle / 2) : 0);
        image.depth[pixel] = bestT;
      }
      for (int c = 0; c < 3; ++c) {
        image.rgba[pixel * 4 + static_cast<std::size_t>(c)] = toUnorm8(colour[c]);
      }
    }
  }
  return image;
}

std::vector<bool> interiorMask(const ReferenceImage& image, int margin) {
  std::vector<bool> mask(image.faceId.size(), false);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::int32_t id = image.faceId[rowMajorIndex(x, y, image.width)];
      bool interior = true;
      for (int dy = -margin; dy <= margin && interior; ++dy) {
        for (int dx = -margin; dx <= margin && interior; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) {
            continue;
          }
          interior = image.faceId[rowMajorIndex(nx, ny, image.width)] == id;
        }
      }
      mask[rowMajorIndex(x, y, image.width)] = interior;
    }
  }
  return mask;
}

}  // namespace lightlab::testing

#include "render/teach_overlays.hpp"

#include "render/surface_probe.hpp"

#include "lightlab/shading.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace lightlab {

glm::vec4 colourFromRgba32(unsigned int rgba) {
  const auto channel = [rgba](int shift) { return static_cast<float>((rgba >> shift) & 0xFFu) / 255.0f; };
  return glm::vec4(channel(0), channel(8), channel(16), channel(24));
}

const std::vector<NormalSample>& TeachOverlays::samplesOf(const TriangleMesh& mesh, std::size_t budget, bool faces) {
  const SampleKey key{&mesh, mesh.positions.size(), mesh.indices.size(), budget, faces};
  auto it = m_samples.find(key);
  if (it == m_samples.end()) {
    if (m_samples.size() > 64) {
      m_samples.clear();
    }
    it = m_samples.emplace(key, sampleNormals(mesh, budget, faces)).first;
  }
  return it->second;
}

void TeachOverlays::drawNormals(const Scene& scene, NormalTransformMode mode, bool vertexNormals, bool faceNormals,
                                const Camera& camera, Viewport viewport, MeshLibrary& meshes,
                                const std::filesystem::path& base) {
  const NormalTransformMode wrongMode =
      mode == NormalTransformMode::InverseTranspose ? NormalTransformMode::ModelMatrix : mode;
  std::size_t parts = 0;
  for (const SceneObject& object : scene.objects) {
    parts += meshes.resolve(object.mesh, base).parts.size();
  }
  const int kinds = (vertexNormals ? 1 : 0) + (faceNormals ? 1 : 0);
  if (parts == 0 || kinds == 0) {
    return;
  }
  const glm::mat4 viewProjection = projectionMatrix(camera, viewport.aspect()) * viewMatrix(camera);
  const std::size_t budget = std::max<std::size_t>(8, kMaxNormalLines / (parts * static_cast<std::size_t>(kinds)));
  std::vector<glm::vec3> wrong, correct;
  for (const SceneObject& object : scene.objects) {
    const ResolvedMesh& mesh = meshes.resolve(object.mesh, base);
    const glm::mat4 objectMatrix = object.modelMatrix();
    const Aabb world = mesh.bounds.transformed(objectMatrix);
    const float length = world.empty() ? 0.1f : 0.08f * glm::length(world.extent());
    for (const MeshPart& part : mesh.parts) {
      const glm::mat4 model = objectMatrix * part.local;
      const auto m = normalTransformFor(wrongMode, model);
      const auto right = normalTransformFor(NormalTransformMode::InverseTranspose, model);
      if (!m || !right) {
        continue;
      }
      for (const bool faces : {false, true}) {
        if (!(faces ? faceNormals : vertexNormals)) {
          continue;
        }
        for (const NormalSample& sample : samplesOf(*part.mesh, budget, faces)) {
          const glm::vec3 at = glm::vec3(model * glm::vec4(sample.position, 1.0f));
          const glm::vec3 n = safeNormalize(right->linear * sample.normal);
          if (glm::dot(n, camera.eye - at) <= 0.0f) {
            continue;  // on the far side: it would stick out past the silhouette
          }
          correct.push_back(at);
          correct.push_back(at + length * n);
          wrong.push_back(at);
          wrong.push_back(at + length * safeNormalize(m->linear * sample.normal + m->offset));
        }
      }
    }
  }
  m_overlay->drawLines(viewProjection, wrong, colourFromRgba32(kWrongNormalColour), true);
  m_overlay->drawLines(viewProjection, correct, colourFromRgba32(kCorrectNormalColour), true);
}

void TeachOverlays::drawProbe(const ProbeReading& reading, std::size_t light, const Camera& camera, Viewport viewport) {
  const float length = probeArrowLength(reading, camera.fovyDeg);
  std::vector<OverlayArrow> arrows;
  for (const ProbeArrow& a : probeArrows(reading, light, length)) {
    glm::vec4 c = colourFromRgba32(a.colour);
    c.w = 1.0f;
    arrows.push_back({a.from, a.to, c});
  }
  m_overlay->drawArrows(camera, viewport, arrows, 4.0f);
}

}  // namespace lightlab

#include "render/surface_probe.hpp"

#include "lightlab/raycast.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightlab {

std::optional<SurfaceAnchor> pickSurface(const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, const Camera& camera,
                                         Viewport viewport, glm::vec2 windowPos) {
  const Ray ray = rayThroughPixel(camera, viewport, windowPos);
  std::optional<SurfaceAnchor> best;
  float bestT = 0.0f;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ResolvedMesh& mesh = meshes.resolve(scene.objects[i].mesh, baseFolder);
    const glm::mat4 objectMatrix = scene.objects[i].modelMatrix();
    for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
      const MeshPart& part = mesh.parts[p];
      const auto inverse = inverseOf(objectMatrix * part.local);
      if (!inverse) {
        continue;  // a singular object is not drawn either
      }
      const auto hit = intersect(ray, *part.mesh, *inverse);
      if (hit && hit->t > 0.0f && (!best || hit->t < bestT)) {
        bestT = hit->t;
        best = SurfaceAnchor{i, p, part.key, hit->triangle, hit->barycentric, hit->objectPosition};
      }
    }
  }
  return best;
}

std::optional<SurfaceAnchor> followSurface(const Scene& scene, MeshLibrary& meshes,
                                           const std::filesystem::path& baseFolder, const SurfaceAnchor& anchor) {
  if (anchor.object >= scene.objects.size()) {
    return std::nullopt;
  }
  const ResolvedMesh& mesh = meshes.resolve(scene.objects[anchor.object].mesh, baseFolder);
  if (anchor.part >= mesh.parts.size()) {
    return std::nullopt;
  }
  const MeshPart& part = mesh.parts[anchor.part];
  if (part.key == anchor.partKey) {
    return anchor;
  }
  const auto nearest = closestPoint(*part.mesh, anchor.partPosition);
  if (!nearest) {
    return std::nullopt;
  }
  SurfaceAnchor moved = anchor;
  moved.partKey = part.key;
  moved.triangle = nearest->triangle;
  moved.barycentric = nearest->barycentric;
  // partPosition stays where the point was placed, so going back to the
  // first mesh finds the original point, not one that drifted.
  return moved;
}

std::optional<ProbeReading> readProbe(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
                                      const Camera& camera, const SurfaceAnchor& anchor, const RenderOptions& options) {
  if (anchor.object >= scene.objects.size()) {
    return std::nullopt;
  }
  const SceneObject& object = scene.objects[anchor.object];
  const ResolvedMesh& mesh = meshes.resolve(object.mesh, baseFolder);
  if (anchor.part >= mesh.parts.size() || mesh.parts[anchor.part].key != anchor.partKey) {
    return std::nullopt;
  }
  const MeshPart& part = mesh.parts[anchor.part];
  if (anchor.triangle >= part.mesh->triangleCount()) {
    return std::nullopt;
  }
  const glm::mat4 model = object.modelMatrix() * part.local;
  const auto normalTransform = normalTransformFor(options.normalMode, model);
  if (!normalTransform) {
    return std::nullopt;
  }
  const TriangleMesh& m = *part.mesh;
  const glm::vec3& b = anchor.barycentric;
  std::array<glm::vec3, 3> worldPositions{}, worldNormals{};
  glm::vec3 objectPosition(0.0f), objectNormal(0.0f);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint32_t index = m.indices[3 * static_cast<std::size_t>(anchor.triangle) + k];
    objectPosition += b[static_cast<int>(k)] * m.positions[index];
    objectNormal += b[static_cast<int>(k)] * m.normals[index];
    // As phong.vert: world = M·p, normal = N·n + offset (per vertex).
    worldPositions[k] = glm::vec3(model * glm::vec4(m.positions[index], 1.0f));
    worldNormals[k] = normalTransform->linear * m.normals[index] + normalTransform->offset;
  }

  ProbeReading r;
  r.anchor = anchor;
  r.objectPosition = objectPosition;
  // The fragment stage receives the corners' outputs interpolated
  // perspective-correctly, i.e. with these object-space weights.
  r.position = b.x * worldPositions[0] + b.y * worldPositions[1] + b.z * worldPositions[2];
  r.normal = b.x * worldNormals[0] + b.y * worldNormals[1] + b.z * worldNormals[2];
  r.eye = camera.eye;
  r.model = scene.lighting.model;
  r.normalisation = scene.lighting.normalisation;
  r.shininess = object.material.shininess;
  r.specularScale = specularScaleFor(r.model, r.normalisation, r.shininess);

  ShadingInputs inputs = shadingInputsFor(scene, object);
  inputs.eye = camera.eye;  // the camera drawn with (framed or not), as the renderer's u_EyePosition
  r.shading = shade(inputs, r.position, r.normal);
  const Material& mat = object.material;
  for (std::size_t i = 0; i < r.shading.lightCount; ++i) {
    const Light& light = scene.lights[i];
    ProbeLightTerms t;
    t.c = r.shading.lights[i];
    t.kaLa = mat.ka * light.ambient;
    t.kdLdDiffuse = mat.kd * light.diffuse * std::max(t.c.nDotL, 0.0f);
    t.ksLsSpecular = mat.ks * light.specular * (t.c.specularPower * r.specularScale);
    t.total = t.c.total();
    r.lights.push_back(t);
  }

  r.perVertex = scene.lighting.shading == ShadingMode::Vertex;
  glm::vec3 colour = r.shading.unclamped;
  if (r.perVertex) {
    colour = glm::vec3(0.0f);
    for (std::size_t k = 0; k < 3; ++k) {
      r.vertexColours[k] = shade(inputs, worldPositions[k], worldNormals[k]).unclamped;
      colour += b[static_cast<int>(k)] * r.vertexColours[k];
    }
  }
  r.pixelColour = glm::clamp(colour, 0.0f, 1.0f);
  for (int c = 0; c < 3; ++c) {
    r.pixel[static_cast<std::size_t>(c)] = toUnorm8(r.pixelColour[c]);
  }
  return r;
}

}  // namespace lightlab

namespace lightlab {

float probeArrowLength(const ProbeReading& reading, float fovyDeg) {
  return 0.22f * glm::length(reading.position - reading.eye) * std::tan(glm::radians(fovyDeg) * 0.5f) * 2.0f;
}

std::vector<ProbeArrow> probeArrows(const ProbeReading& reading, std::size_t light, float length) {
  std::vector<ProbeArrow> arrows;
  if (light >= reading.lights.size()) {
    return arrows;
  }
  const LightContribution& c = reading.lights[light].c;
  const auto rgba = [](unsigned r, unsigned g, unsigned b) { return 0xFF000000u | (b << 16) | (g << 8) | r; };
  const auto add = [&](char name, const glm::vec3& dir, unsigned int colour) {
    if (glm::dot(dir, dir) > 0.0f) {
      arrows.push_back({name, reading.position, reading.position + length * safeNormalize(dir), colour});
    }
  };
  add('n', reading.shading.n, rgba(255, 220, 40));
  add('l', c.l, rgba(255, 110, 60));
  add('v', reading.shading.v, rgba(60, 210, 255));
  add('r', c.r, rgba(240, 90, 230));
  add('h', c.h, rgba(110, 255, 120));
  return arrows;
}

}  // namespace lightlab

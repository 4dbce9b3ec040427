#include "render/scene_renderer.hpp"
#include "render/shader_program.hpp"

#include "gl/gl.hpp"
#include "gl/mesh_buffer.hpp"
#include "gl/program.hpp"
#include "render/lighting_variant.hpp"
#include "render/program_cache.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

namespace {

// Uniform names of the sorted light arrays, made once instead of per draw.
struct LightUniformNames {
  std::string position, direction, ambient, diffuse, specular, attenuation;
};
std::vector<LightUniformNames> lightUniformNames(const char* array) {
  std::vector<LightUniformNames> names;
  for (std::size_t i = 0; i < kMaxLights; ++i) {
    const std::string base = std::string(array) + "[" + std::to_string(i) + "].";
    names.push_back({base + "position", base + "direction", base + "ambient", base + "diffuse", base + "specular",
                     base + "attenuation"});
  }
  return names;
}
const LightUniformNames& pointLightNames(int i) {
  static const std::vector<LightUniformNames> names = lightUniformNames("u_PointLights");
  return names[static_cast<std::size_t>(i)];
}
const LightUniformNames& directionalLightNames(int i) {
  static const std::vector<LightUniformNames> names = lightUniformNames("u_DirectionalLights");
  return names[static_cast<std::size_t>(i)];
}

}  // namespace

struct SceneRenderer::Impl {
  ProgramCache programs{ShaderFileSource(), "phong.vert", "phong.frag"};
  gl::Program flat;
  // The variant drawn last: the one a reload checks the new text with, and
  // the one whose likely successors are built ahead of need.
  LightingVariant lastVariant;
  // GPU copies of meshes by MeshPart::key, with the draw that last used
  // them. A copy unused for kEvictAfterDraws draws is deleted, so swapping
  // meshes, tessellations or reloaded glTF models never accumulates GPU memory.
  // Drawing a simplified copy counts as a use of its full mesh's copy.
  struct CachedBuffer {
    gl::MeshBuffer buffer;
    std::uint64_t lastUsed = 0;
  };
  static constexpr std::uint64_t kEvictAfterDraws = 120;
  std::map<std::string, CachedBuffer> buffers;
  std::uint64_t drawCount = 0;
  std::uint64_t revision = 0;  // programs rebuilt (a shader reload, other files)
  gl::MeshBuffer markerMesh;
  gl::MeshBuffer lineMesh;

  // Builds the last drawn variant from the new text (of `fresh`'s files, or
  // of the current ones after an edit) and the flat program; only when both
  // build does the renderer take them and empty its cache, so a shader that
  // fails keeps every program it had.
  bool rebuild(std::optional<ProgramCache> fresh, std::string* error) {
    ProgramCache& cache = fresh ? *fresh : programs;
    std::string problem;
    gl::Program lit = cache.buildUncached(lastVariant, &problem);
    if (!lit.valid()) {
      *error = problem;
      return false;
    }
    gl::Program flatProgram = buildProgram(cache.shaders(), {"flat_color.vert", "flat_color.frag", {}}, &problem);
    if (!flatProgram.valid()) {
      *error = problem;
      return false;
    }
    cache.clear(lastVariant, std::move(lit));
    if (fresh) {
      programs = std::move(*fresh);
    }
    flat = std::move(flatProgram);
    ++revision;
    return true;
  }

  const gl::MeshBuffer& bufferFor(const MeshPart& part) {
    auto it = buffers.find(part.key);
    if (it == buffers.end()) {
      it = buffers.emplace(part.key, CachedBuffer{gl::MeshBuffer(*part.mesh), 0}).first;
    }
    it->second.lastUsed = drawCount;
    if (!part.fullKey.empty()) {
      if (const auto full = buffers.find(part.fullKey); full != buffers.end()) {
        full->second.lastUsed = drawCount;
      }
    }
    return it->second.buffer;
  }

  void evictUnusedBuffers() {
    std::erase_if(buffers, [this](const auto& entry) { return entry.second.lastUsed + kEvictAfterDraws < drawCount; });
  }

  // The lights in the program's order (lightUploadOrder: points, then
  // directional); returns the place of scene light `termLight` in it, or -1.
  int setLights(const gl::Program& p, const Scene& scene, int termLight) {
    const LightUploadOrder order = lightUploadOrder(scene.lights);
    int points = 0, directionals = 0, termPlace = -1;
    for (std::size_t k = 0; k < order.count; ++k) {
      const int index = order.indices[k];
      const Light& l = scene.lights[static_cast<std::size_t>(index)];
      if (index == termLight) {
        termPlace = static_cast<int>(k);
      }
      if (l.type == LightType::Point) {
        const LightUniformNames& n = pointLightNames(points++);
        p.set(n.position, l.position);
        p.set(n.attenuation, l.attenuation);
        p.set(n.ambient, l.ambient);
        p.set(n.diffuse, l.diffuse);
        p.set(n.specular, l.specular);
      } else {
        const LightUniformNames& n = directionalLightNames(directionals++);
        p.set(n.direction, l.direction);
        p.set(n.ambient, l.ambient);
        p.set(n.diffuse, l.diffuse);
        p.set(n.specular, l.specular);
      }
    }
    return termPlace;
  }
};

LightMarker lightMarkerFor(const Light& light, const Camera& camera) {
  const float distance = glm::length(camera.eye - camera.target);
  LightMarker marker;
  marker.radius = 0.04f * distance * std::tan(glm::radians(camera.fovyDeg) * 0.5f);
  if (light.type == LightType::Point) {
    marker.position = light.position;
  } else {
    const float len = glm::length(light.direction);
    const glm::vec3 dir = len > 0.0f ? light.direction / len : glm::vec3(0.0f, 1.0f, 0.0f);
    marker.position = camera.target + dir * (0.8f * distance * std::tan(glm::radians(camera.fovyDeg) * 0.5f));
  }
  return marker;
}

SceneRenderer::SceneRenderer() : m_impl(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() = default;

std::unique_ptr<SceneRenderer> SceneRenderer::create(ShaderFileSource shaders, std::string* error) {
  std::unique_ptr<SceneRenderer> renderer(new SceneRenderer());
  Impl& d = *renderer->m_impl;
  if (!d.rebuild(ProgramCache(std::move(shaders), "phong.vert", "phong.frag"), error)) {
    return nullptr;
  }
  return renderer;
}

bool SceneRenderer::reloadShaders(std::string* error) {
  return m_impl->rebuild(std::nullopt, error);
}

bool SceneRenderer::useProgramFiles(const std::string& vertexFile, const std::string& fragmentFile,
                                    std::string* error) {
  return m_impl->rebuild(ProgramCache(m_impl->programs.shaders(), vertexFile, fragmentFile), error);
}

bool SceneRenderer::prepareProgramAhead() {
  return m_impl->programs.buildOneAhead();
}

bool SceneRenderer::hasProgramsToPrepare() const {
  return m_impl->programs.hasPlannedWork();
}

const ProgramCache& SceneRenderer::programs() const {
  return m_impl->programs;
}

std::uint64_t SceneRenderer::revision() const {
  return m_impl->revision;
}

bool SceneRenderer::holdsMeshCopy(const std::string& key) const {
  return m_impl->buffers.contains(key);
}

RenderReport SceneRenderer::draw(const Scene& scene, const Camera& camera, MeshLibrary& meshes,
                                 const std::filesystem::path& baseFolder, Viewport viewport,
                                 const RenderOptions& options) {
  RenderReport report;
  Impl& d = *m_impl;
  glViewport(0, 0, viewport.width, viewport.height);
  glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  const glm::mat4 viewProjection = projectionMatrix(camera, viewport.aspect()) * viewMatrix(camera);
  const LightingVariant variant = lightingVariantFor(scene.lighting, scene.lights, options.terms);
  std::string programError;
  const gl::Program* chosen = d.programs.get(variant, &programError);
  if (!programError.empty()) {
    report.problems.push_back(programError + (chosen ? "\n(drawn with the last program that built)" : ""));
  }
  if (!chosen) {
    glUseProgram(0);
    ++d.drawCount;
    return report;
  }
  d.lastVariant = variant;
  d.programs.planAhead(variant);
  const gl::Program& program = *chosen;
  program.use();
  program.set("u_ViewProjectionMatrix", viewProjection);
  program.set("u_EyePosition", camera.eye);
  const int termPlace = d.setLights(program, scene, options.termLight);
  if (options.terms == TermView::Attenuation) {
    program.set("u_TermLight", termPlace);
  }
  const bool energy = scene.lighting.normalisation != SpecularNormalisation::None;

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const ResolvedMesh& mesh = meshes.resolve(object.mesh, baseFolder);
    if (!mesh.error.empty()) {
      report.problems.push_back("objects[" + std::to_string(i) + "]: " + mesh.error);
      continue;
    }
    const Material& m = object.material;
    program.set("u_Ka", m.ka);
    program.set("u_Kd", m.kd);
    program.set("u_Ks", m.ks);
    program.set("u_Shininess", m.shininess);
    if (energy) {
      program.set("u_SpecularScale", specularScaleFor(scene.lighting.model, scene.lighting.normalisation, m.shininess));
    }
    const glm::mat4 objectMatrix = object.modelMatrix();
    for (const MeshPart& part : mesh.parts) {
      const glm::mat4 model = objectMatrix * part.local;
      const auto normal = normalTransformFor(options.normalMode, model);
      if (!normal) {
        report.problems.push_back("objects[" + std::to_string(i) +
                                  "]: the model matrix is singular (a zero scale?); it has no normal matrix");
        continue;
      }
      program.set("u_ModelMatrix", model);
      program.set("u_NormalMatrix", normal->linear);
      program.set("u_NormalOffset", normal->offset);
      d.bufferFor(part).draw();
    }
  }

  if (options.drawLightMarkers) {
    if (!d.markerMesh.valid()) {
      d.markerMesh = gl::MeshBuffer(makeSphere({12, 6}));
    }
    d.flat.use();
    for (const Light& l : scene.lights) {
      const bool point = l.type == LightType::Point;
      if (!point && !options.drawDirectionalMarkers) {
        continue;
      }
      const LightMarker marker = lightMarkerFor(l, camera);
      const glm::vec3 colour = glm::clamp(l.diffuse, 0.0f, 1.0f);
      d.flat.set("u_Color", glm::vec4(colour, 1.0f));
      const glm::mat4 mvp =
          viewProjection * glm::scale(glm::translate(glm::mat4(1.0f), marker.position), glm::vec3(marker.radius));
      d.flat.set("u_MvpMatrix", mvp);
      d.markerMesh.draw();
      if (!point) {
        if (!d.lineMesh.valid()) {
          const glm::vec3 unitLine[2] = {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f)};
          d.lineMesh = gl::MeshBuffer(unitLine, GL_LINES);
        }
        // A segment from the marker a third of the way to the target: the
        // light's rays, pointing at the object.
        glm::mat4 line(1.0f);
        line[0] = glm::vec4((camera.target - marker.position) * 0.35f, 0.0f);
        line[3] = glm::vec4(marker.position, 1.0f);
        d.flat.set("u_MvpMatrix", viewProjection * line);
        d.lineMesh.draw();
      }
    }
  }
  glUseProgram(0);
  d.evictUnusedBuffers();
  ++d.drawCount;
  return report;
}

}  // namespace lightlab

#include "render/scene_renderer.hpp"
#include "render/shader_program.hpp"

#include "gl/gl.hpp"
#include "gl/mesh_buffer.hpp"
#include "gl/program.hpp"
#include "render/shader_constants.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <string>
#include <vector>

namespace lightlab {

struct SceneRenderer::Impl {
  ShaderFileSource shaders;
  std::string vertexFile = "phong.vert";
  std::string fragmentFile = "phong.frag";
  gl::Program perFragment;
  gl::Program perVertex;
  gl::Program flat;
  // Term isolation programs, built on first use (and again after a reload).
  gl::Program perFragmentTerms;
  gl::Program perVertexTerms;
  std::string termError;  // why they failed to build (not retried until the next reload)
  // GPU copies of meshes by MeshPart::key, with the draw that last used
  // them. A copy unused for kEvictAfterDraws draws is deleted, so swapping
  // meshes, tessellations or reloaded glTF models never accumulates GPU memory.
  struct CachedBuffer {
    gl::MeshBuffer buffer;
    std::uint64_t lastUsed = 0;
  };
  static constexpr std::uint64_t kEvictAfterDraws = 120;
  std::map<std::string, CachedBuffer> buffers;
  std::uint64_t drawCount = 0;
  gl::MeshBuffer markerMesh;
  gl::MeshBuffer lineMesh;

  bool build(std::string* error) {
    std::string problem;
    gl::Program fragment = buildProgram(shaders, {vertexFile, fragmentFile, shaderConstantDefines()}, &problem);
    if (!fragment.valid()) {
      *error = problem;
      return false;
    }
    gl::Program vertex =
        buildProgram(shaders, {vertexFile, fragmentFile, shaderConstantDefines({"LIGHTLAB_PER_VERTEX"})}, &problem);
    if (!vertex.valid()) {
      *error = problem;
      return false;
    }
    gl::Program flatProgram = buildProgram(shaders, {"flat_color.vert", "flat_color.frag", {}}, &problem);
    if (!flatProgram.valid()) {
      *error = problem;
      return false;
    }
    perFragment = std::move(fragment);
    perVertex = std::move(vertex);
    flat = std::move(flatProgram);
    perFragmentTerms = gl::Program();
    perVertexTerms = gl::Program();
    termError.clear();
    return true;
  }

  // The program with LIGHTLAB_TERM_MASK for `shading`, built when first asked for.
  const gl::Program* termProgram(ShadingMode shading, std::string* error) {
    gl::Program& p = shading == ShadingMode::Vertex ? perVertexTerms : perFragmentTerms;
    if (!p.valid() && termError.empty()) {
      std::vector<std::string> defines{"LIGHTLAB_TERM_MASK"};
      if (shading == ShadingMode::Vertex) {
        defines.emplace_back("LIGHTLAB_PER_VERTEX");
      }
      p = buildProgram(shaders, {vertexFile, fragmentFile, shaderConstantDefines(defines)}, &termError);
    }
    *error = termError;
    return p.valid() ? &p : nullptr;
  }

  const gl::MeshBuffer& bufferFor(const MeshPart& part) {
    auto it = buffers.find(part.key);
    if (it == buffers.end()) {
      it = buffers.emplace(part.key, CachedBuffer{gl::MeshBuffer(*part.mesh), 0}).first;
    }
    it->second.lastUsed = drawCount;
    return it->second.buffer;
  }

  void evictUnusedBuffers() {
    std::erase_if(buffers, [this](const auto& entry) { return entry.second.lastUsed + kEvictAfterDraws < drawCount; });
  }

  static void setLights(const gl::Program& p, const Scene& scene) {
    const auto count = static_cast<int>(std::min(scene.lights.size(), kMaxLights));
    p.set("u_LightCount", count);
    for (int i = 0; i < count; ++i) {
      const Light& l = scene.lights[static_cast<std::size_t>(i)];
      const std::string base = "u_Lights[" + std::to_string(i) + "].";
      p.set(base + "type", shaderValue(l.type));
      p.set(base + "position", l.position);
      p.set(base + "direction", l.direction);
      p.set(base + "ambient", l.ambient);
      p.set(base + "diffuse", l.diffuse);
      p.set(base + "specular", l.specular);
      p.set(base + "attenuation", l.attenuation);
    }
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
  renderer->m_impl->shaders = std::move(shaders);
  if (!renderer->m_impl->build(error)) {
    return nullptr;
  }
  return renderer;
}

bool SceneRenderer::reloadShaders(std::string* error) {
  return m_impl->build(error);
}

bool SceneRenderer::useProgramFiles(const std::string& vertexFile, const std::string& fragmentFile,
                                    std::string* error) {
  const std::string oldVertex = m_impl->vertexFile, oldFragment = m_impl->fragmentFile;
  m_impl->vertexFile = vertexFile;
  m_impl->fragmentFile = fragmentFile;
  if (!m_impl->build(error)) {
    m_impl->vertexFile = oldVertex;
    m_impl->fragmentFile = oldFragment;
    return false;
  }
  return true;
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
  const gl::Program* chosen = scene.lighting.shading == ShadingMode::Vertex ? &d.perVertex : &d.perFragment;
  if (options.terms != TermView::All) {
    std::string error;
    if (const gl::Program* terms = d.termProgram(scene.lighting.shading, &error)) {
      chosen = terms;
    } else {
      report.problems.push_back("term isolation shaders failed to build:\n" + error);
    }
  }
  const gl::Program& program = *chosen;
  program.use();
  if (chosen != &d.perVertex && chosen != &d.perFragment) {
    program.set("u_TermMask", shaderValue(options.terms));
    program.set("u_TermLight", options.termLight);
  }
  program.set("u_ViewProjectionMatrix", viewProjection);
  program.set("u_EyePosition", camera.eye);
  program.set("u_LightingModel", shaderValue(scene.lighting.model));
  Impl::setLights(program, scene);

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
    program.set("u_SpecularScale", specularScaleFor(scene.lighting.model, scene.lighting.normalisation, m.shininess));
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

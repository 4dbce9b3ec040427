#include "viewer/teach_tools.hpp"

#include "render/comparison_renderer.hpp"
#include "render/overlay_renderer.hpp"
#include "render/surface_probe.hpp"
#include "render/teach_overlays.hpp"
#include "ui/panels.hpp"
#include "ui/show_code_window.hpp"
#include "ui/teach_panels.hpp"
#include "viewer/webgl_export.hpp"

#include "lightlab/exponent_match.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

constexpr float kClickSlopPx = 4.0f;

// The scene as the Phong and the Blinn-Phong side draw it: the same α the
// user set, or on the Blinn-Phong side e'(α) when matching.
Scene withModel(const Scene& scene, const UiState& ui, LightingModel model, bool matched) {
  Scene s = scene;
  s.lighting.model = model;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const float alpha = phongShininess(scene, ui, i);
    s.objects[i].material.shininess =
        model == LightingModel::BlinnPhong && matched ? static_cast<float>(matchedBlinnPhongExponent(alpha)) : alpha;
  }
  return s;
}

Scene withShading(const Scene& scene, ShadingMode mode) {
  Scene s = scene;
  s.lighting.shading = mode;
  return s;
}

std::optional<bool> onOff(const std::string& word) {
  if (word == "on") {
    return true;
  }
  if (word == "off") {
    return false;
  }
  return std::nullopt;
}

// The difference view, the probe's arrows and the normals draw with GL
// objects of their own (render/comparison_renderer, render/teach_overlays).
bool needsOwnGl(const TeachState& t) {
  return t.difference || (t.probeOpen && t.probe) || (t.normalsOpen && (t.vertexNormals || t.faceNormals));
}

}  // namespace

struct TeachTools::Impl {
  std::unique_ptr<OverlayRenderer> overlay;
  std::optional<TeachOverlays> drawnOverlays;  // made with the overlay renderer
  TeachOverlays& overlays() {
    if (!drawnOverlays) {
      drawnOverlays.emplace(*overlay);
    }
    return *drawnOverlays;
  }
  std::unique_ptr<DifferenceRenderer> difference;
  ExportedShaders exportedShaders;  // Show code's text
  std::optional<Copy> copy;         // Show code's Copy, this frame
  bool glFailed = false;
  bool clickCandidate = false;
  // What the last difference measurement was of.
  std::optional<Scene> measuredScene;
  bool measuredMatched = false;

  Viewport viewportOf(const ViewRect& view) const {
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    return Viewport{std::max(1, static_cast<int>(std::lround(view.width * scale.x))),
                    std::max(1, static_cast<int>(std::lround(view.height * scale.y)))};
  }

  // The mouse in the view's framebuffer pixels, snapped to the pixel centre
  // so the read-out is the pixel's.
  std::optional<glm::vec2> mousePixel(const ViewRect& view, Viewport vp) const {
    const ImGuiIO& io = ImGui::GetIO();
    const float x = (io.MousePos.x - view.x) * io.DisplayFramebufferScale.x;
    const float y = (io.MousePos.y - view.y) * io.DisplayFramebufferScale.y;
    if (x < 0.0f || y < 0.0f || x >= static_cast<float>(vp.width) || y >= static_cast<float>(vp.height)) {
      return std::nullopt;
    }
    return glm::vec2(std::floor(x) + 0.5f, std::floor(y) + 0.5f);
  }

  bool ensureGl() {
    if (overlay && difference) {
      return true;
    }
    if (glFailed) {
      return false;
    }
    std::string error;
    const ShaderFileSource shaders = ShaderFileSource::fromEnvironment();
    overlay = OverlayRenderer::create(shaders, &error);
    difference = overlay ? DifferenceRenderer::create(shaders, &error) : nullptr;
    if (!overlay || !difference) {
      std::cerr << "lightlab: teach tools: " << error << "\n";
      glFailed = true;
      return false;
    }
    return true;
  }

  // The box the objects cover in the view, in window coordinates: where the
  // Teach windows should not open. Empty when none is in front of the camera.
  ViewRect objectsOnScreen(const Scene& scene, MeshLibrary& meshes, const fs::path& base, const Camera& camera,
                           const ViewRect& view) const {
    const Viewport vp{std::max(1, static_cast<int>(view.width)), std::max(1, static_cast<int>(view.height))};
    glm::vec2 lo(1e30f), hi(-1e30f);
    const auto include = [&](const glm::vec3& world) {
      const glm::vec3 at = project(camera, vp, world);
      if (at.z >= 0.0f && at.z <= 1.0f) {
        lo = glm::min(lo, glm::vec2(at));
        hi = glm::max(hi, glm::vec2(at));
      }
    };
    for (const SceneObject& object : scene.objects) {
      const ResolvedMesh& mesh = meshes.resolve(object.mesh, base);
      const glm::mat4 objectMatrix = object.modelMatrix();
      std::size_t vertices = 0;
      for (const MeshPart& part : mesh.parts) {
        vertices += part.mesh->positions.size();
      }
      if (vertices <= 20000) {
        // The silhouette itself (a sphere's box projects a fifth wider).
        for (const MeshPart& part : mesh.parts) {
          const glm::mat4 model = objectMatrix * part.local;
          for (const glm::vec3& p : part.mesh->positions) {
            include(glm::vec3(model * glm::vec4(p, 1.0f)));
          }
        }
        continue;
      }
      const Aabb box = mesh.bounds.transformed(objectMatrix);
      for (int corner = 0; corner < 8 && !box.empty(); ++corner) {
        include(glm::vec3((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                          (corner & 4) ? box.max.z : box.min.z));
      }
    }
    lo = glm::max(lo, glm::vec2(0.0f));
    hi = glm::min(hi, glm::vec2(view.width, view.height));
    if (hi.x <= lo.x || hi.y <= lo.y) {
      return ViewRect{};
    }
    return ViewRect{view.x + lo.x, view.y + lo.y, hi.x - lo.x, hi.y - lo.y};
  }
};

TeachTools::TeachTools() : m_impl(std::make_unique<Impl>()) {}
TeachTools::~TeachTools() = default;

void TeachTools::releaseGl() {
  m_impl->drawnOverlays.reset();
  m_impl->overlay.reset();
  m_impl->difference.reset();
}

void TeachTools::adjust(RenderOptions& options, const UiState& ui) const {
  options.normalMode = ui.teach.normalMode;
  options.terms = ui.teach.terms;
  options.termLight = ui.teach.termLight;
}

namespace {

// The surface point a click nearest the view's centre would pick: the centre
// itself, else the first hit on rings around it (8 directions, 24 rings out
// to the view's edge). The probe's keyboard way: between the spheres of a
// sweep the centre itself is background.
std::optional<SurfaceAnchor> pickNearestCentre(const Scene& scene, MeshLibrary& meshes, const fs::path& baseFolder,
                                               const Camera& camera, Viewport vp) {
  const glm::vec2 centre(std::floor(static_cast<float>(vp.width) * 0.5f) + 0.5f,
                         std::floor(static_cast<float>(vp.height) * 0.5f) + 0.5f);
  if (auto hit = pickSurface(scene, meshes, baseFolder, camera, vp, centre)) {
    return hit;
  }
  constexpr int kRings = 24;
  constexpr int kDirections = 8;
  const float reach = 0.5f * static_cast<float>(std::max(vp.width, vp.height));
  for (int ring = 1; ring <= kRings; ++ring) {
    const float radius = reach * static_cast<float>(ring) / kRings;
    for (int k = 0; k < kDirections; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / kDirections;
      const glm::vec2 at = centre + radius * glm::vec2(std::cos(angle), std::sin(angle));
      if (at.x < 0.0f || at.y < 0.0f || at.x >= static_cast<float>(vp.width) || at.y >= static_cast<float>(vp.height)) {
        continue;
      }
      if (auto hit = pickSurface(scene, meshes, baseFolder, camera, vp,
                                 glm::vec2(std::floor(at.x) + 0.5f, std::floor(at.y) + 0.5f))) {
        return hit;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

bool TeachTools::frame(Scene& scene, UiState& ui, MeshLibrary& meshes, const fs::path& baseFolder, const ViewRect& view,
                       bool orbitClick) {
  TeachState& t = ui.teach;
  Impl& d = *m_impl;
  const Tessellation tess{t.sphereSegments, std::max(2, t.sphereSegments / 2)};
  if (meshes.tessellation().segments != tess.segments || meshes.tessellation().rings != tess.rings) {
    meshes.setTessellation(tess);
  }
  const Viewport vp = d.viewportOf(view);
  const Camera camera = effectiveCamera(scene, meshes, baseFolder, vp.aspect());
  RenderOptions options;
  adjust(options, ui);

  // A click released where it was pressed places the probe.
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    d.clickCandidate = orbitClick && t.probeOpen;
  }
  const auto pixel = d.mousePixel(view, vp);
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && d.clickCandidate) {
    d.clickCandidate = false;
    if (pixel && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] <= kClickSlopPx * kClickSlopPx) {
      t.probe = pickSurface(scene, meshes, baseFolder, camera, vp, *pixel);
      if (t.probe) {
        if (const auto r = readProbe(scene, meshes, baseFolder, camera, *t.probe, options)) {
          // For scripts and the end-to-end test: what the read-out says this pixel is.
          std::cout << "probe: pixel " << static_cast<int>(pixel->x) << " " << static_cast<int>(pixel->y) << " object "
                    << t.probe->object << " rgb " << int(r->pixel[0]) << " " << int(r->pixel[1]) << " "
                    << int(r->pixel[2]) << std::endl;
        }
      }
    }
  }
  if (std::exchange(t.probeAtCentreRequested, false)) {
    if (auto picked = pickNearestCentre(scene, meshes, baseFolder, camera, vp)) {
      t.probe = picked;
    }
  }
  t.probeReading.reset();
  if (t.probe) {
    t.probe = followSurface(scene, meshes, baseFolder, *t.probe);
  }
  if (t.probe) {
    t.probeReading = readProbe(scene, meshes, baseFolder, camera, *t.probe, options);
  }
  t.hoverReading.reset();
  if (t.probeOpen && t.hoverReadout && pixel && !io.WantCaptureMouse && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    if (const auto anchor = pickSurface(scene, meshes, baseFolder, camera, vp, *pixel)) {
      t.hoverReading = readProbe(scene, meshes, baseFolder, camera, *anchor, options);
    }
  }
  t.lobeReading.reset();
  if (t.explorerOpen) {
    if (t.probeReading) {
      t.lobeReading = t.probeReading;
    } else if (!scene.objects.empty()) {
      const std::size_t index =
          static_cast<std::size_t>(std::clamp(ui.selectedObject, 0, static_cast<int>(scene.objects.size()) - 1));
      const glm::vec3 centre(scene.objects[index].modelMatrix() * glm::vec4(0, 0, 0, 1));
      const glm::vec3 at = project(camera, vp, centre);
      if (const auto anchor = pickSurface(scene, meshes, baseFolder, camera, vp, glm::vec2(at))) {
        t.lobeReading = readProbe(scene, meshes, baseFolder, camera, *anchor, options);
      }
    }
  }

  bool changed = false;
  ToolWindowArea area;
  area.view = view;
  if (t.explorerOpen || t.probeOpen || t.normalsOpen || t.compareOpen || t.codeOpen) {
    area.objects = d.objectsOnScreen(scene, meshes, baseFolder, camera, view);
    area.labels = viewLabelBoxes(scene, ui, t, ViewOverlay{view, camera});
  }
  if (t.split != SplitMode::Off) {
    area.reservedTop = viewLabelHeight() * 1.6f;  // the captions' row
  }
  changed |= shininessExplorerWindow(scene, ui, t, area);
  probeWindow(scene, t, area);
  changed |= normalMatrixWindow(scene, ui, t, area);
  changed |= comparisonWindow(scene, ui, t, area);
  if (t.codeOpen) {
    d.exportedShaders.update(scene);  // made again only when the lighting or the lights changed
    const ShaderCode code{&d.exportedShaders.vertex(), &d.exportedShaders.fragment(), d.exportedShaders.error()};
    switch (showCodeWindow(code, t, area)) {
      case ShaderCopy::Vertex: {
        const std::string& text = d.exportedShaders.vertex();
        const int lines = lineCount(text);
        d.copy = Copy{text, formatted(i18n::trn("Copied the vertex shader (%d line)",
                                                "Copied the vertex shader (%d lines)", lines),
                                      lines)};
        break;
      }
      case ShaderCopy::Fragment: {
        const std::string& text = d.exportedShaders.fragment();
        const int lines = lineCount(text);
        d.copy = Copy{text, formatted(i18n::trn("Copied the fragment shader (%d line)",
                                                "Copied the fragment shader (%d lines)", lines),
                                      lines)};
        break;
      }
      case ShaderCopy::None: break;
    }
  }
  viewLabels(scene, ui, t, ViewOverlay{view, camera});
  if (!io.WantCaptureMouse) {
    hoverTooltip(scene, t);
  }
  return changed;
}

bool TeachTools::drawsTheSceneAlone(const UiState& ui) const {
  return ui.teach.split == SplitMode::Off && !needsOwnGl(ui.teach);
}

RenderReport TeachTools::draw(SceneRenderer& renderer, const Scene& scene, UiState& ui, const Camera& camera,
                              MeshLibrary& meshes, const fs::path& baseFolder, Viewport viewport,
                              const RenderOptions& options) {
  Impl& d = *m_impl;
  TeachState& t = ui.teach;
  const bool needsGl = needsOwnGl(t);
  const bool haveGl = needsGl && d.ensureGl();
  RenderReport report;
  if (t.difference && haveGl) {
    const Scene a = withModel(scene, ui, LightingModel::Phong, false);
    const Scene b = withModel(scene, ui, LightingModel::BlinnPhong, t.splitMatched);
    report = d.difference->draw(renderer, a, b, camera, meshes, baseFolder, viewport, options, t.differenceGain);
    const bool stale = !d.measuredScene || *d.measuredScene != scene || d.measuredMatched != t.splitMatched;
    // Measured on demand, or once the scene has settled (no button held):
    // never on idle frames, which are not drawn at all.
    if (t.measureRequested || (stale && !ImGui::IsAnyMouseDown())) {
      t.differenceMax = d.difference->measureLast().maxDifference;
      t.measureRequested = false;
      d.measuredScene = scene;
      d.measuredMatched = t.splitMatched;
      t.differenceStale = false;
    } else {
      t.differenceStale = stale;
    }
  } else if (t.split != SplitMode::Off) {
    const int split = static_cast<int>(std::lround(t.divider * static_cast<float>(viewport.width)));
    if (t.split == SplitMode::Models) {
      report = drawSplit(renderer, withModel(scene, ui, LightingModel::Phong, false),
                         withModel(scene, ui, LightingModel::BlinnPhong, t.splitMatched), camera, meshes, baseFolder,
                         viewport, options, split);
    } else {
      report = drawSplit(renderer, withShading(scene, ShadingMode::Vertex), withShading(scene, ShadingMode::Fragment),
                         camera, meshes, baseFolder, viewport, options, split);
    }
  } else {
    report = renderer.draw(scene, camera, meshes, baseFolder, viewport, options);
  }
  if (!haveGl) {
    return report;
  }
  if (t.normalsOpen && (t.vertexNormals || t.faceNormals)) {
    d.overlays().drawNormals(scene, t.normalMode, t.vertexNormals, t.faceNormals, camera, viewport, meshes, baseFolder);
  }
  if (t.probeOpen && t.probe) {
    if (const auto r = readProbe(scene, meshes, baseFolder, camera, *t.probe, options)) {
      d.overlays().drawProbe(*r, static_cast<std::size_t>(t.probeLight), camera, viewport);
    }
  }
  return report;
}

std::optional<TeachTools::Copy> TeachTools::takeCopy() {
  return std::exchange(m_impl->copy, std::nullopt);
}

void TeachTools::reloadShaders() {
  m_impl->exportedShaders.reload();
}

std::optional<std::string> TeachTools::command(const std::string& argument, UiState& ui) {
  TeachState& t = ui.teach;
  std::istringstream in(argument);
  std::string what, value;
  in >> what >> value;
  const auto flag = onOff(value);
  if (what == "explorer" && flag) {
    t.explorerOpen = *flag;
  } else if (what == "probe" && flag) {
    t.probeOpen = *flag;
  } else if (what == "normals" && flag) {
    t.normalsOpen = *flag;
  } else if (what == "compare" && flag) {
    t.compareOpen = *flag;
  } else if (what == "code" && flag) {
    t.codeOpen = *flag;
  } else if (what == "vertex-normals" && flag) {
    t.normalsOpen = t.normalsOpen || *flag;
    t.vertexNormals = *flag;
  } else if (what == "normal-matrix" && (value == "inverse-transpose" || value == "model" || value == "model-w1")) {
    t.normalMode = value == "model" ? NormalTransformMode::ModelMatrix
                                    : (value == "model-w1" ? NormalTransformMode::ModelMatrixW1
                                                           : NormalTransformMode::InverseTranspose);
  } else if (what == "split" && (value == "off" || value == "models" || value == "shading")) {
    t.split = value == "off" ? SplitMode::Off : (value == "models" ? SplitMode::Models : SplitMode::Shading);
    t.difference = t.difference && t.split == SplitMode::Off;
  } else if (what == "divider" && !value.empty()) {
    try {
      t.divider = std::clamp(std::stof(value), 0.0f, 1.0f);
    } catch (const std::exception&) {
      return "teach divider: expected a number from 0 to 1";
    }
  } else if (what == "difference" && flag) {
    t.difference = *flag;
    if (*flag) {
      t.split = SplitMode::Off;
    }
  } else if (what == "terms" && !value.empty()) {
    const std::pair<const char*, TermView> names[] = {{"all", TermView::All},
                                                      {"ambient", TermView::Ambient},
                                                      {"diffuse", TermView::Diffuse},
                                                      {"specular", TermView::Specular},
                                                      {"attenuation", TermView::Attenuation}};
    const auto it = std::find_if(std::begin(names), std::end(names), [&](const auto& n) { return value == n.first; });
    if (it == std::end(names)) {
      return "teach terms: expected all, ambient, diffuse, specular or attenuation";
    }
    t.terms = it->second;
  } else if (what == "segments" && !value.empty()) {
    try {
      t.sphereSegments = std::clamp(std::stoi(value), 4, 128);
    } catch (const std::exception&) {
      return "teach segments: expected a number";
    }
  } else {
    return "teach: unknown '" + argument +
           "' (explorer|probe|normals|compare|code|vertex-normals on|off, normal-matrix MODE, split "
           "off|models|shading, "
           "divider F, difference on|off, terms NAME, segments N)";
  }
  return std::nullopt;
}

}  // namespace lightlab

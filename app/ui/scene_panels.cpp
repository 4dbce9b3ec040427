#include "ui/material_presets.hpp"
#include "ui/panels.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/ui_ranges.hpp"
#include "ui/widgets.hpp"

#include "labels/number_text.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/exponent_match.hpp"
#include "lightlab/parameters.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace lightlab {

using i18n::tr;

namespace {

constexpr BuiltinMesh kMeshes[] = {BuiltinMesh::Cube, BuiltinMesh::Sphere, BuiltinMesh::Torus, BuiltinMesh::Plane};
constexpr const char* kMeshLabels[] = {i18n::trNoop("Cube"), i18n::trNoop("Sphere"), i18n::trNoop("Torus"),
                                       i18n::trNoop("Plane")};

std::size_t selectedIndex(const Scene& scene, UiState& ui) {
  ui.selectedObject = std::clamp(ui.selectedObject, 0, static_cast<int>(scene.objects.size()) - 1);
  return static_cast<std::size_t>(ui.selectedObject);
}

// "Object 1 of 3" chooser, shown only when there is more than one object.
void objectChooser(const Scene& scene, UiState& ui) {
  if (scene.objects.size() < 2) {
    return;
  }
  const std::size_t selected = selectedIndex(scene, ui);
  char preview[48];
  std::snprintf(preview, sizeof preview, tr("Object %zu of %zu"), selected + 1, scene.objects.size());
  std::vector<std::string> names;
  names.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    char name[48];
    std::snprintf(name, sizeof name, tr("Object %zu"), i + 1);
    names.emplace_back(name);
  }
  int chosen = static_cast<int>(selected);
  if (widgets::combo(trLabel("Editing"), &chosen, names, preview, tr("Editing object"))) {
    ui.selectedObject = chosen;
  }
}

std::string describeOp(const TransformOp& op) {
  char text[96];
  if (const auto* t = std::get_if<Translate>(&op)) {
    std::snprintf(text, sizeof text, "T(%.2g, %.2g, %.2g)", displayedG(t->offset.x), displayedG(t->offset.y),
                  displayedG(t->offset.z));
  } else if (const auto* r = std::get_if<Rotate>(&op)) {
    std::snprintf(text, sizeof text, "R(%.3g°, [%.2g %.2g %.2g])", displayedG(r->angleDeg), displayedG(r->axis.x),
                  displayedG(r->axis.y), displayedG(r->axis.z));
  } else {
    const auto& s = std::get<Scale>(op);
    std::snprintf(text, sizeof text, "S(%.2g, %.2g, %.2g)", displayedG(s.factors.x), displayedG(s.factors.y),
                  displayedG(s.factors.z));
  }
  return text;
}

// One transform op's sliders. Returns true on change; keeps the op valid.
bool editOp(TransformOp& op) {
  bool changed = false;
  if (auto* t = std::get_if<Translate>(&op)) {
    changed |= widgets::slider3(trLabel("Offset"), &t->offset, ui_ranges::kTranslate);
  } else if (auto* r = std::get_if<Rotate>(&op)) {
    changed |= widgets::slider(trLabel("Angle°"), &r->angleDeg, parameters::kAngleDeg, "%.1f°");
    glm::vec3 axis = r->axis;
    if (widgets::slider3(trLabel("Axis"), &axis, ui_ranges::kAxis, "%.2f", Rotate{}.axis)) {
      if (glm::length(axis) > 1e-4f) {  // a zero axis is not a rotation
        r->axis = axis;
        changed = true;
      }
    }
    const float buttonWidth = ImGui::GetFontSize() * 2.2f;
    const glm::vec3 units[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const char* names[] = {"x", "y", "z"};
    const char* axisNames[] = {tr("Rotate about x"), tr("Rotate about y"), tr("Rotate about z")};
    ImGui::TextDisabled("%s", tr("about"));
    for (int i = 0; i < 3; ++i) {
      ImGui::SameLine();
      if (widgets::button(names[i], buttonWidth, 0.0f, axisNames[i])) {
        r->axis = units[i];
        changed = true;
      }
    }
  } else {
    auto& s = std::get<Scale>(op);
    changed |= widgets::slider3(trLabel("Factors"), &s.factors, ui_ranges::kScale);
    s.factors = glm::max(s.factors, glm::vec3(ui_ranges::kScale.min));
    widgets::sameLineOrWrap(widgets::buttonWidth("1:1:1"));
    if (widgets::smallButton("1:1:1", tr("Uniform scale"))) {
      s.factors = glm::vec3(s.factors.x);
      changed = true;
    }
    widgets::tooltip(tr("Make the scale uniform (all factors = x)"));
  }
  return changed;
}

bool transformStackEditor(TransformStack& stack) {
  bool changed = false;
  // M as the slides write it: the product in list order; the last op acts first.
  std::string product = "M = ";
  if (stack.empty()) {
    product += "I";
  }
  for (std::size_t i = 0; i < stack.size(); ++i) {
    product += (i ? " · " : "") + describeOp(stack[i]);
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(product.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("%s", tr("The last operation listed acts on the vertices first."));

  std::optional<std::size_t> removeAt, moveUp, moveDown;
  for (std::size_t i = 0; i < stack.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    const char* kind = std::holds_alternative<Translate>(stack[i])
                           ? tr("Translate")
                           : (std::holds_alternative<Rotate>(stack[i]) ? tr("Rotate") : tr("Scale"));
    ImGui::Separator();
    ImGui::Text("%zu. %s", i + 1, kind);
    const float w = ImGui::GetFrameHeight();
    ImGui::SameLine(ImGui::GetContentRegionMax().x - 3.0f * w - 2.0f * ImGui::GetStyle().ItemSpacing.x);
    ImGui::BeginDisabled(i == 0);
    if (widgets::arrowButton("up", ImGuiDir_Up, tr("Move up"))) {
      moveUp = i;
    }
    widgets::tooltip(tr("Move up: earlier in the product, acts later"));
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(i + 1 == stack.size());
    if (widgets::arrowButton("down", ImGuiDir_Down, tr("Move down"))) {
      moveDown = i;
    }
    widgets::tooltip(tr("Move down: later in the product, acts earlier"));
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (widgets::button("x", w, w, tr("Remove this operation"))) {
      removeAt = i;
    }
    widgets::tooltip(tr("Remove this operation"));
    changed |= editOp(stack[i]);
    ImGui::PopID();
  }
  if (moveUp) {
    std::swap(stack[*moveUp], stack[*moveUp - 1]);
    changed = true;
  }
  if (moveDown) {
    std::swap(stack[*moveDown], stack[*moveDown + 1]);
    changed = true;
  }
  if (removeAt) {
    stack.erase(stack.begin() + static_cast<std::ptrdiff_t>(*removeAt));
    changed = true;
  }
  ImGui::Separator();
  if (widgets::button(trLabel("+ Translate"))) {
    stack.push_back(Translate{});
    changed = true;
  }
  widgets::sameLineOrWrap(widgets::buttonWidth(trLabel("+ Rotate")));
  if (widgets::button(trLabel("+ Rotate"))) {
    stack.push_back(Rotate{});
    changed = true;
  }
  widgets::sameLineOrWrap(widgets::buttonWidth(trLabel("+ Scale")));
  if (widgets::button(trLabel("+ Scale"))) {
    stack.push_back(Scale{});
    changed = true;
  }
  widgets::sameLineOrWrap(widgets::buttonWidth(trLabel("Reset")));
  if (widgets::button(trLabel("Reset"), 0.0f, 0.0f, tr("Reset the transform stack"))) {
    stack.clear();
    changed = true;
  }
  widgets::tooltip(tr("Remove all operations: M = I"));
  return changed;
}

}  // namespace

bool objectPanel(Scene& scene, UiState& ui) {
  bool changed = false;
  objectChooser(scene, ui);
  SceneObject& object = scene.objects[selectedIndex(scene, ui)];
  if (const auto* gltf = std::get_if<GltfMeshRef>(&object.mesh)) {
    ImGui::Text(tr("Mesh: glTF %s"), gltf->path.c_str());
    ImGui::TextDisabled("%s", tr("Pick a built-in mesh to replace it:"));
  }
  int current = -1;
  if (const auto* builtin = std::get_if<BuiltinMesh>(&object.mesh)) {
    current = static_cast<int>(std::find(std::begin(kMeshes), std::end(kMeshes), *builtin) - std::begin(kMeshes));
  }
  for (int i = 0; i < 4; ++i) {
    if (i) {
      widgets::sameLineOrWrap(widgets::choiceWidth(trLabel(kMeshLabels[i])));
    }
    if (widgets::radio(tr("Mesh"), trLabel(kMeshLabels[i]), current == i)) {
      object.mesh = kMeshes[i];
      changed = true;
    }
  }
  ImGui::Spacing();
  ImGui::TextUnformatted(tr("Transform stack"));
  changed |= transformStackEditor(object.transforms);
  return changed;
}

bool materialPanel(Scene& scene, UiState& ui) {
  bool changed = false;
  objectChooser(scene, ui);
  const std::size_t index = selectedIndex(scene, ui);
  Material& m = scene.objects[index].material;
  changed |= widgets::colour3(trLabel("k_a ambient"), &m.ka, parameters::kReflectance);
  changed |= widgets::colour3(trLabel("k_d diffuse"), &m.kd, parameters::kReflectance);
  changed |= widgets::colour3(trLabel("k_s specular"), &m.ks, parameters::kReflectance);
  // The lecture's scalar k_s: scales the specular colour, keeping its hue.
  const float peak = std::max({m.ks.x, m.ks.y, m.ks.z});
  float ks = peak;
  if (widgets::slider("k_s", &ks, parameters::kReflectance, "%.2f", Material{}.ks.x)) {
    m.ks = peak > 1e-4f ? m.ks * (ks / peak) : glm::vec3(ks);
    m.ks = glm::clamp(m.ks, parameters::kReflectance.min, parameters::kReflectance.max);
    changed = true;
  }
  widgets::helpMarker(tr("The lecture's single specular coefficient. It scales the k_s colour above."));

  const widgets::SliderBand bands[] = {
      {ui_ranges::kShininessSlider.min, parameters::kBroadHighlightBelow, tr("broad highlights < 100"),
       theme::u32(theme::colours().bandBroad)},
      {parameters::kMetalsFrom, parameters::kMetalsTo, tr("metals 100–500"), theme::u32(theme::colours().bandMetals)},
  };
  float alpha = phongShininess(scene, ui, index);
  if (widgets::logSlider(trLabel("α shininess"), &alpha, ui_ranges::kShininessSlider, bands)) {
    setPhongShininess(scene, ui, index, alpha);
    changed = true;
  }
  if (ui.matchHighlight && scene.lighting.model == LightingModel::BlinnPhong) {
    ImGui::TextColored(theme::colours().warningText, tr("Blinn-Phong exponent e' = %.1f (matches α = %.1f)"),
                       static_cast<double>(m.shininess), static_cast<double>(alpha));
  }
  if (m.ks == glm::vec3(0.0f)) {
    if (widgets::button(trLabel("Add the specular term"))) {
      m.ks = glm::vec3(1.0f);
      setPhongShininess(scene, ui, index, 32.0f);
      changed = true;
    }
    widgets::tooltip(tr("k_s = 1, α = 32: the slides' examples have no specular term"));
  }
  ImGui::TextUnformatted(tr("Presets"));
  for (const MaterialPreset& preset : materialPresets()) {
    const char* name = trLabel(preset.name.data());  // a literal: the table's
    if (&preset != &materialPresets().front()) {
      widgets::sameLineOrWrap(widgets::buttonWidth(name));
    }
    if (widgets::button(name)) {
      const float presetAlpha = preset.shininess;
      m = applyPreset(m, preset);
      setPhongShininess(scene, ui, index, presetAlpha);
      changed = true;
    }
    widgets::tooltip(tr(preset.description.data()));
  }
  return changed;
}

bool modelPanel(Scene& scene, UiState& ui) {
  bool changed = false;
  const LightingModel before = scene.lighting.model;
  if (widgets::radio(tr("Lighting model"), trLabel("Phong"), before == LightingModel::Phong)) {
    setLightingModel(scene, ui, LightingModel::Phong);
  }
  widgets::tooltip("s = max(r·v, 0), r = 2(n·l)n − l");
  widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Blinn-Phong")));
  if (widgets::radio(tr("Lighting model"), trLabel("Blinn-Phong"), before == LightingModel::BlinnPhong)) {
    setLightingModel(scene, ui, LightingModel::BlinnPhong);
  }
  widgets::tooltip("s = max(n·h, 0), h = normalize(l + v)");
  changed |= scene.lighting.model != before;

  bool match = ui.matchHighlight;
  if (widgets::checkbox(trLabel("Match highlight size"), &match)) {
    setMatchHighlight(scene, ui, match);
    changed = true;
  }
  widgets::helpMarker(
      tr("In Blinn-Phong, use the exponent e' whose highlight has Phong's half-intensity width for the α you set "
         "(e' is about 4α). Switching models then keeps the highlight's size."));

  ImGui::TextUnformatted(tr("Shading"));
  float column = widgets::besideLabel(trLabel("Per fragment"));
  if (widgets::radio(tr("Shading"), trLabel("Per fragment"), scene.lighting.shading == ShadingMode::Fragment)) {
    scene.lighting.shading = ShadingMode::Fragment;
    changed = true;
  }
  widgets::tooltip(tr("Phong shading: the equation at every pixel"));
  widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Per vertex")), column);
  if (widgets::radio(tr("Shading"), trLabel("Per vertex"), scene.lighting.shading == ShadingMode::Vertex)) {
    scene.lighting.shading = ShadingMode::Vertex;
    changed = true;
  }
  widgets::tooltip(
      tr("Gouraud shading: the equation at each vertex, colours interpolated (as the slides' vertex shaders)"));

  // Energy normalisation of the specular term; the slides' equation has none.
  ImGui::TextUnformatted(tr("Specular"));
  column = widgets::besideLabel(trLabel("Not normalised"));
  if (widgets::radio(tr("Specular"), trLabel("Not normalised"),
                     scene.lighting.normalisation == SpecularNormalisation::None)) {
    scene.lighting.normalisation = SpecularNormalisation::None;
    changed = true;
  }
  widgets::tooltip(tr("ks·Ls·s^α: the slides' equation"));
  widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Energy")), column);
  if (widgets::radio(tr("Specular"), trLabel("Energy"),
                     scene.lighting.normalisation == SpecularNormalisation::Energy)) {
    scene.lighting.normalisation = SpecularNormalisation::Energy;
    changed = true;
  }
  widgets::tooltip(
      tr("× (α+2)/2π for Phong, × (α+8)/8π for Blinn-Phong: the lobe keeps its energy, so a sharper highlight gets "
         "brighter"));
  if (scene.lighting.normalisation == SpecularNormalisation::Energy) {
    const float e = scene
                        .objects[std::clamp<std::size_t>(static_cast<std::size_t>(std::max(0, ui.selectedObject)), 0,
                                                         scene.objects.size() - 1)]
                        .material.shininess;
    ImGui::TextDisabled(tr("specular × %.3f for exponent %.4g"),
                        static_cast<double>(specularScaleFor(scene.lighting.model, scene.lighting.normalisation, e)),
                        static_cast<double>(e));
  }
  return changed;
}

bool lightsPanel(Scene& scene, UiState& ui) {
  bool changed = false;
  std::optional<std::size_t> removeAt;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    Light& l = scene.lights[i];
    ImGui::PushID(static_cast<int>(i));
    const glm::vec3 swatch = glm::clamp(l.diffuse, 0.0f, 1.0f);
    // The marker's colour, as a dot before the light's name.
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float r = ImGui::GetFontSize() * 0.35f;
    const ImVec2 centre(at.x + r, at.y + ImGui::GetFrameHeight() * 0.5f);
    ImGui::GetWindowDrawList()->AddCircleFilled(
        centre, r, ImGui::ColorConvertFloat4ToU32(ImVec4(swatch.x, swatch.y, swatch.z, 1.0f)));
    // Ringed in the theme's border colour: a white light's dot on light panels.
    ImGui::GetWindowDrawList()->AddCircle(centre, r, ImGui::GetColorU32(ImGuiCol_Border));
    ImGui::Dummy(ImVec2(2.0f * r, ImGui::GetFrameHeight()));
    ImGui::SameLine();
    char shown[96];
    const bool dragging = ui.activeLight && *ui.activeLight == static_cast<int>(i);
    std::snprintf(shown, sizeof shown, dragging ? tr("Light %zu: %s (dragging)") : tr("Light %zu: %s"), i + 1,
                  l.type == LightType::Point ? tr("point") : tr("directional"));
    const std::string title = std::string(shown) + "###light";
    char typeGroup[64];
    std::snprintf(typeGroup, sizeof typeGroup, tr("Light %zu type"), i + 1);
    char removeName[64];
    std::snprintf(removeName, sizeof removeName, tr("Remove light %zu"), i + 1);
    if (widgets::treeSection(title.c_str(), true)) {
      int type = l.type == LightType::Point ? 0 : 1;
      if (widgets::radio(typeGroup, trLabel("Point"), type == 0)) {
        l.type = LightType::Point;
        changed = true;
      }
      widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Directional")));
      if (widgets::radio(typeGroup, trLabel("Directional"), type == 1)) {
        l.type = LightType::Directional;
        changed = true;
      }
      // At the row's right end, or under it where the row is full (200 % text).
      const float removeWidth = widgets::buttonWidth(trLabel("Remove"));
      widgets::sameLineOrWrap(removeWidth);
      ImGui::SetCursorPosX(std::max(ImGui::GetCursorPosX(), ImGui::GetContentRegionMax().x - removeWidth));
      ImGui::BeginDisabled(scene.lights.size() <= 1);
      if (widgets::button(trLabel("Remove"), 0.0f, 0.0f, removeName)) {
        removeAt = i;
      }
      ImGui::EndDisabled();
      if (l.type == LightType::Point) {
        changed |=
            widgets::slider3(trLabel("Position"), &l.position, ui_ranges::kLightPosition, "%.2f", Light{}.position);
        widgets::tooltip(tr("World space. Or drag the light's marker in the view."));
      } else {
        glm::vec3 d = l.direction;
        if (widgets::slider3(trLabel("Direction"), &d, ui_ranges::kLightDirection, "%.2f", Light{}.direction) &&
            glm::length(d) > 1e-4f) {
          l.direction = d;
          changed = true;
        }
        widgets::tooltip(tr("Towards the light, from the surface (u_LightDirection). Or drag its marker."));
      }
      changed |= widgets::intensity3(trLabel("L_a ambient"), &l.ambient, parameters::kLightIntensity);
      changed |= widgets::intensity3(trLabel("L_d diffuse"), &l.diffuse, parameters::kLightIntensity);
      changed |= widgets::intensity3(trLabel("L_s specular"), &l.specular, parameters::kLightIntensity);
      if (l.type == LightType::Point) {
        glm::vec3 att = l.attenuation;
        if (widgets::slider3(trLabel("Attenuation"), &att, parameters::kAttenuation, "%.3f", Light{}.attenuation)) {
          if (att.x + att.y + att.z > 1e-6f) {  // 1/(a + b·d + c·d²) needs one non-zero
            l.attenuation = att;
            changed = true;
          }
        }
        widgets::tooltip(tr("a, b, c of 1/(a + b·d + c·d²); not all zero"));
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (removeAt && scene.lights.size() > 1) {
    scene.lights.erase(scene.lights.begin() + static_cast<std::ptrdiff_t>(*removeAt));
    changed = true;
  }
  ImGui::BeginDisabled(scene.lights.size() >= kMaxLights);
  if (widgets::button(trLabel("+ Add light"))) {
    Light l;
    l.ambient = glm::vec3(0.0f);
    l.position = {-3.0f, 3.0f, 3.0f};
    scene.lights.push_back(l);
    changed = true;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled(i18n::trn("%zu of %zu light", "%zu of %zu lights", static_cast<long>(kMaxLights)),
                      scene.lights.size(), kMaxLights);
  return changed;
}

bool cameraPanel(Scene& scene, UiState&, UiActions& actions) {
  bool changed = false;
  Camera& c = scene.camera;
  changed |= widgets::slider3(trLabel("Eye"), &c.eye, ui_ranges::kCameraPosition, "%.2f", Camera{}.eye);
  changed |= widgets::slider3(trLabel("Target"), &c.target, ui_ranges::kCameraPosition, "%.2f", Camera{}.target);
  changed |= widgets::slider(trLabel("fovy°"), &c.fovyDeg, parameters::kFovyDeg, "%.1f°");
  float nearPlane = c.nearPlane, farPlane = c.farPlane;
  if (widgets::slider(trLabel("Near"), &nearPlane, ui_ranges::kNearPlane, "%.3f") && nearPlane < c.farPlane) {
    c.nearPlane = nearPlane;
    changed = true;
  }
  if (widgets::slider(trLabel("Far"), &farPlane, ui_ranges::kFarPlane, "%.1f") && farPlane > c.nearPlane) {
    c.farPlane = farPlane;
    changed = true;
  }
  if (c.eye == c.target) {
    c.eye = c.target + glm::vec3(0.0f, 0.0f, 1.0f);
  }
  if (changed) {
    c.frame = false;
  }
  if (widgets::button(trLabel("Frame object (F)"))) {
    actions.ask(Command::FrameCamera);
  }
  widgets::sameLineOrWrap(widgets::buttonWidth(trLabel("Reset camera (R)")));
  if (widgets::button(trLabel("Reset camera (R)"))) {
    actions.ask(Command::ResetCamera);
  }
  changed |= widgets::colour3(trLabel("Background"), &scene.background, parameters::kBackground);
  ImGui::TextDisabled("%s", tr("Drag: orbit · Shift+drag or middle: pan · wheel: zoom"));
  return changed;
}

}  // namespace lightlab

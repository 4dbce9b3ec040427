// The Teach menu, the normal-matrix lesson, the comparisons window and the
// labels over the 3D view.
#include "ui/teach_panels.hpp"
#include "ui/panels.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "labels/number_text.hpp"
#include "labels/view_labels.hpp"
#include "labels/window_placement.hpp"
#include "lightlab/exponent_match.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ImGui::FindWindowByName: where the other Teach windows are

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace lightlab {

using i18n::tr;

namespace {

std::size_t selected(const Scene& scene, const UiState& ui) {
  return static_cast<std::size_t>(std::clamp(ui.selectedObject, 0, static_cast<int>(scene.objects.size()) - 1));
}

// A matrix as a table, rows as written on the slides (GLM stores columns).
template <int C, int R>
void matrixTable(const char* id, const glm::mat<C, R, float>& m, int highlightColumn = -1) {
  if (!ImGui::BeginTable(id, C, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    return;
  }
  for (int row = 0; row < R; ++row) {
    ImGui::TableNextRow();
    for (int col = 0; col < C; ++col) {
      ImGui::TableSetColumnIndex(col);
      const float v = m[col][row];
      const bool mark = col == highlightColumn && v != 0.0f;
      if (mark) {
        ImGui::TextColored(theme::colours().markedNumber, "%8.3f", displayed(v, 3));
      } else {
        ImGui::Text("%8.3f", displayed(v, 3));
      }
    }
  }
  ImGui::EndTable();
}

bool isUniform(const glm::mat3& m) {
  // M = s·R exactly when MᵀM = s²·I.
  const glm::mat3 g = glm::transpose(m) * m;
  const float s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0f;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      if (std::abs(g[c][r] - (c == r ? s2 : 0.0f)) > 1e-4f * std::max(1.0f, s2)) {
        return false;
      }
    }
  }
  return true;
}

// What the two colours of the normal lines mean (the lines come from
// viewer/teach_tools.cpp's drawNormals).
void normalLegend(NormalTransformMode mode) {
  const float line = ImGui::GetTextLineHeight();
  const auto swatch = [line](unsigned int colour) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + line * 0.4f),
                                              ImVec2(p.x + line * 1.5f, p.y + line * 0.6f), colour);
    ImGui::Dummy(ImVec2(line * 1.5f, line));
    ImGui::SameLine();
  };
  swatch(kCorrectNormalColour);
  ImGui::TextColored(theme::colours().correctNormal, "%s", tr("n' = (M^-1)^T n: correct, perpendicular"));
  swatch(kWrongNormalColour);
  ImGui::TextColored(theme::colours().wrongNormal, "%s",
                     mode == NormalTransformMode::ModelMatrixW1 ? tr("n' = M·(n, 1): wrong, bent and shifted")
                                                                : tr("n' = M n: wrong under non-uniform scale"));
  ImGui::TextDisabled("%s", tr("Under a uniform scale the two coincide (green drawn on top)."));
}

// Their windows' names are trLabel() of these (a title in the language, the English's ID).
constexpr const char* kToolWindows[] = {"Shininess explorer", "Vector probe", "Normal matrix", "Comparisons",
                                        "Show code"};

ScreenRect screenRect(const ViewRect& r) {
  return {r.x, r.y, r.x + r.width, r.y + r.height};
}

}  // namespace

int placeToolWindow(const char* name, const ToolWindowArea& area, float estimateWidth, float estimateHeight,
                    bool overSidebar) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float margin = ImGui::GetStyle().ItemSpacing.x;
  // At most the view's height (and the whole window's width); the content
  // scrolls beyond.
  const float maxHeight = std::max(ImGui::GetFontSize() * 6.0f, area.view.height - area.reservedTop - 2.0f * margin);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(viewport->Size.x - 2.0f * margin, maxHeight));
  const int flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

  // Placed when it appears, with the size it had when last open or the
  // estimate; placed again once ImGui has measured it (the frame after it
  // first appears, or when its content grew or shrank before the user
  // moved it), so it never overlaps the objects by the estimate's error.
  ImGuiWindow* self = ImGui::FindWindowByName(name);
  const bool appearing = !self || !self->WasActive;
  const ImGuiID keyX = ImHashStr("lightlab.placedX"), keyY = ImHashStr("lightlab.placedY");
  const ImGuiID keyW = ImHashStr("lightlab.placedW"), keyH = ImHashStr("lightlab.placedH");
  float width = estimateWidth, height = estimateHeight;
  bool place = appearing;
  if (self && self->SizeFull.x > 0.0f) {
    width = self->SizeFull.x;
    height = self->SizeFull.y;
    const ImGuiStorage& st = self->StateStorage;
    const bool untouched = std::abs(self->Pos.x - st.GetFloat(keyX, -1.0f)) < 1.0f &&
                           std::abs(self->Pos.y - st.GetFloat(keyY, -1.0f)) < 1.0f;
    const bool resized = std::abs(width - st.GetFloat(keyW, 0.0f)) > 2.0f ||
                         std::abs(std::min(height, maxHeight) - st.GetFloat(keyH, 0.0f)) > 2.0f;
    // Never placed with a measured size (it opened for the first time on the
    // frame before, when ImGui keeps a new window hidden to measure it).
    const bool estimated = st.GetFloat(keyW, 0.0f) == 0.0f;
    place = place || estimated || (untouched && resized);
  }
  if (!place) {
    return flags;
  }
  height = std::min(height, maxHeight);
  WindowPlacementInput in;
  in.screen = ScreenRect{viewport->Pos.x, viewport->Pos.y, viewport->Pos.x + viewport->Size.x,
                         viewport->Pos.y + viewport->Size.y};
  in.view = screenRect(area.view);
  if (!overSidebar) {
    in.screen.x0 = std::max(in.screen.x0, in.view.x0);  // the places it may take are the view's
  }
  in.objects = area.objects.width > 0.0f ? screenRect(area.objects) : ScreenRect{};
  in.reservedTop = area.reservedTop;
  in.margin = margin;
  for (const ViewRect& l : area.labels) {
    in.labels.push_back(screenRect(l));
  }
  for (const char* other : kToolWindows) {
    const ImGuiWindow* w = ImGui::FindWindowByName(trLabel(other));
    if (std::string_view(trLabel(other)) != name && w && (w->Active || w->WasActive)) {
      in.others.push_back({w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x, w->Pos.y + w->Size.y});
    }
  }
  const ScreenRect r = placeWindow(in, width, height);
  ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0), ImGuiCond_Always);
  if (self) {
    self->StateStorage.SetFloat(keyX, r.x0);
    self->StateStorage.SetFloat(keyY, r.y0);
    self->StateStorage.SetFloat(keyW, self->SizeFull.x > 0.0f ? width : 0.0f);
    self->StateStorage.SetFloat(keyH, self->SizeFull.x > 0.0f ? height : 0.0f);
  }
  return flags;
}

void teachMenu(TeachState& teach) {
  if (!widgets::beginMenu(trLabel("Teach"))) {
    return;
  }
  if (widgets::menuItem(trLabel("Shininess explorer"), nullptr, teach.explorerOpen)) {
    teach.explorerOpen = !teach.explorerOpen;
  }
  if (widgets::menuItem(trLabel("Vector probe"), nullptr, teach.probeOpen)) {
    teach.probeOpen = !teach.probeOpen;
  }
  if (widgets::menuItem(trLabel("Normal matrix"), nullptr, teach.normalsOpen)) {
    teach.normalsOpen = !teach.normalsOpen;
  }
  if (widgets::menuItem(trLabel("Comparisons"), nullptr, teach.compareOpen)) {
    teach.compareOpen = !teach.compareOpen;
  }
  if (widgets::menuItem(trLabel("Show code"), nullptr, teach.codeOpen)) {
    teach.codeOpen = !teach.codeOpen;
  }
  widgets::tooltip(
      tr("The vertex and fragment shaders File > Export as WebGL page... writes for this scene, with Copy"));
  ImGui::Separator();
  if (widgets::menuItem(trLabel("Labels on objects"), nullptr, teach.labels)) {
    teach.labels = !teach.labels;
  }
  widgets::tooltip(tr("α over each object when the scene has more than one (the shininess sweep)"));
  widgets::endMenu();
}

bool normalMatrixWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area) {
  if (!teach.normalsOpen) {
    return false;
  }
  bool changed = false;
  const float font = ImGui::GetFontSize();
  const char* title = trLabel("Normal matrix");
  const int flags = placeToolWindow(title, area, font * 27.0f, font * 24.0f);
  if (ImGui::Begin(title, &teach.normalsOpen, flags)) {
    widgets::windowHeading(tr("Normal matrix"), &teach.normalsOpen);
    // Long lines wrap rather than widen the window past the object's side.
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + font * 22.0f);
    const std::size_t index = selected(scene, ui);
    SceneObject& object = scene.objects[index];
    const glm::mat4 m = object.modelMatrix();
    ImGui::TextUnformatted(tr("Normals to world space with:"));
    const struct {
      NormalTransformMode mode;
      const char* label;
      const char* tip;
    } modes[] = {
        {NormalTransformMode::InverseTranspose, "N = (M^-1)^T",
         i18n::trNoop("The normal matrix: stays perpendicular to the surface")},
        {NormalTransformMode::ModelMatrix, "M", i18n::trNoop("The model matrix itself: wrong under non-uniform scale")},
        {NormalTransformMode::ModelMatrixW1, "M·(n, 1)",
         i18n::trNoop("w = 1: the translation is added to the normal as well")},
    };
    for (const auto& mode : modes) {
      if (&mode != modes) {
        ImGui::SameLine();
      }
      if (widgets::radio(tr("Normals transformed with"), mode.label, teach.normalMode == mode.mode)) {
        teach.normalMode = mode.mode;
      }
      widgets::tooltip(tr(mode.tip));
    }
    ImGui::Text(tr("M of object %zu (det of 3×3 = %.4g):"), index + 1, displayedG(glm::determinant(glm::mat3(m))));
    matrixTable("M", m, teach.normalMode == NormalTransformMode::ModelMatrixW1 ? 3 : -1);
    const auto normal = normalMatrixOf(m);
    if (!normal) {
      ImGui::TextColored(theme::colours().errorText, "%s",
                         tr("M is singular (a zero scale): it has no inverse, so there is no normal matrix. "
                            "The object is not drawn (cuon-matrix's setInverseOf would silently use M itself)."));
    }
    switch (teach.normalMode) {
      case NormalTransformMode::InverseTranspose:
        if (normal) {
          ImGui::TextUnformatted(tr("N = (M^-1)^T of the upper-left 3×3, uploaded as u_NormalMatrix:"));
          matrixTable("N", normal->m);
        }
        break;
      case NormalTransformMode::ModelMatrix:
        ImGui::TextUnformatted(tr("Used for normals: the upper-left 3×3 of M itself:"));
        matrixTable("N", glm::mat3(m));
        break;
      case NormalTransformMode::ModelMatrixW1:
        ImGui::TextUnformatted(
            tr("Used for normals: n' = M·(n, 1), the 4×4 above; its last column (marked) is "
               "added to every normal."));
        break;
    }
    const bool uniform = isUniform(glm::mat3(m));
    ImGui::TextColored(uniform ? theme::colours().successText : theme::colours().warningText, "%s",
                       uniform ? tr("Scale is uniform: M and N give the same directions.")
                               : tr("Scale is non-uniform: M bends the normals off the surface."));
    if (uniform && widgets::button(trLabel("Add a non-uniform scale (2, 0.5, 1)"))) {
      object.transforms.push_back(Scale{{2.0f, 0.5f, 1.0f}});
      changed = true;
    }
    widgets::checkbox(trLabel("Show vertex normals"), &teach.vertexNormals);
    widgets::sameLineIfFits(trLabel("Face normals"), font * 22.0f);
    widgets::checkbox(trLabel("Face normals"), &teach.faceNormals);
    widgets::tooltip(
        tr("Short lines along the normal at an even sample of the vertices (face centres), a few hundred at most, "
           "on the side facing the camera"));
    if (teach.vertexNormals || teach.faceNormals) {
      normalLegend(teach.normalMode);
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  return changed;
}

bool comparisonWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area) {
  if (!teach.compareOpen) {
    return false;
  }
  const float font = ImGui::GetFontSize();
  const char* title = trLabel("Comparisons");
  const int flags = placeToolWindow(title, area, font * 22.0f, font * 20.0f);
  if (ImGui::Begin(title, &teach.compareOpen, flags)) {
    widgets::windowHeading(tr("Comparisons"), &teach.compareOpen);
    // Rows of choices wrap at this width, so the window stays narrow enough
    // to open beside the object.
    const float row = font * 20.0f;
    const char* splitGroup = tr("Split view");
    ImGui::TextUnformatted(splitGroup);
    if (widgets::radio(splitGroup, trLabel("Off"), teach.split == SplitMode::Off && !teach.difference)) {
      teach.split = SplitMode::Off;
      teach.difference = false;
    }
    widgets::sameLineIfFits("Phong | Blinn-Phong", row);
    if (widgets::radio(splitGroup, "Phong | Blinn-Phong", teach.split == SplitMode::Models)) {
      teach.split = SplitMode::Models;
      teach.difference = false;
    }
    widgets::sameLineIfFits(trLabel("Vertex | Fragment"), row);
    if (widgets::radio(splitGroup, trLabel("Vertex | Fragment"), teach.split == SplitMode::Shading)) {
      teach.split = SplitMode::Shading;
      teach.difference = false;
    }
    if (widgets::radio(splitGroup, trLabel("Difference |Phong − Blinn-Phong|"), teach.difference)) {
      teach.difference = true;
      teach.split = SplitMode::Off;
      teach.differenceStale = true;
    }
    widgets::checkbox(trLabel("Blinn-Phong with the matched e'"), &teach.splitMatched);
    const std::size_t index = selected(scene, ui);
    const float alpha = phongShininess(scene, ui, index);
    ImGui::Indent();
    char matched[64];
    std::snprintf(matched, sizeof matched, "α = %.4g → e' = %.4g", static_cast<double>(alpha),
                  matchedBlinnPhongExponent(alpha));
    widgets::textDisabled(matched);
    ImGui::Unindent();
    if (teach.split != SplitMode::Off) {
      widgets::rangeSlider(trLabel("Divider"), &teach.divider, 0.0f, 1.0f, "%.2f");
      widgets::tooltip(tr("Or drag the line in the view"));
    }
    if (teach.difference) {
      widgets::rangeSlider(trLabel("Gain"), &teach.differenceGain, 1.0f, 32.0f, "×%.1f", true);
      widgets::tooltip(tr("The heat map's white is a difference of 255/gain"));
      if (widgets::button(trLabel("Measure"))) {
        teach.measureRequested = true;
      }
      ImGui::SameLine();
      if (teach.differenceMax >= 0) {
        char measured[96];
        std::snprintf(measured, sizeof measured,
                      teach.differenceStale ? tr("max |Phong − Blinn-Phong| = %d/255 (changed since)")
                                            : "max |Phong − Blinn-Phong| = %d/255",
                      teach.differenceMax);
        widgets::text(measured);
      } else {
        widgets::textDisabled(tr("not measured yet"));
      }
    }
    ImGui::SetNextItemWidth(font * 10.0f);
    if (widgets::intSlider(trLabel("Sphere / torus segments"), &teach.sphereSegments, 4, 128)) {
      teach.sphereSegments = std::max(4, teach.sphereSegments);
    }
    widgets::tooltip(
        tr("Coarser meshes show what per-vertex (Gouraud) shading loses inside large triangles. "
           "The contract's images use 64."));
    ImGui::Separator();
    const char* termGroup = tr("Term isolation");
    ImGui::TextUnformatted(termGroup);
    const struct {
      TermView view;
      const char* label;
    } terms[] = {{TermView::All, trLabel("All")},
                 {TermView::Ambient, trLabel("Ambient")},
                 {TermView::Diffuse, trLabel("Diffuse")},
                 {TermView::Specular, trLabel("Specular")},
                 {TermView::Attenuation, trLabel("Attenuation")}};
    for (const auto& t : terms) {
      if (&t != terms) {
        widgets::sameLineIfFits(t.label, row);
      }
      if (widgets::radio(termGroup, t.label, teach.terms == t.view)) {
        teach.terms = t.view;
      }
    }
    if (teach.terms == TermView::Attenuation) {
      teach.termLight = std::clamp(teach.termLight, 0, static_cast<int>(scene.lights.size()) - 1);
      if (scene.lights.size() > 1) {
        int light = teach.termLight + 1;
        if (widgets::intSlider(trLabel("Light"), &light, 1, static_cast<int>(scene.lights.size()),
                               tr("Attenuation of light"))) {
          teach.termLight = light - 1;
        }
      }
      ImGui::TextDisabled("%s", tr("att = 1/(a + b·d + c·d²): black 0 … white 1"));
    }
  }
  ImGui::End();
  return false;
}

std::vector<ViewLabel> viewLabelsFor(const Scene& scene, const UiState& ui, const TeachState& teach,
                                     const Camera& camera, Viewport viewport, float textHeight) {
  std::vector<ViewLabel> labels;
  if (teach.labels && scene.objects.size() > 1) {
    const bool matched = scene.lighting.model == LightingModel::BlinnPhong && ui.matchHighlight;
    labels = exponentLabels(scene, camera, viewport,
                            matched ? std::span<const float>(ui.phongShininess) : std::span<const float>());
  }
  if (teach.probeOpen && teach.probeReading) {
    const ProbeReading& r = *teach.probeReading;
    const auto more = probeLabels(r, static_cast<std::size_t>(teach.probeLight), probeArrowLength(r, camera.fovyDeg),
                                  camera, viewport, textHeight);
    labels.insert(labels.end(), more.begin(), more.end());
  }
  if (teach.split != SplitMode::Off) {
    const std::size_t index = selected(scene, ui);
    const float alpha = phongShininess(scene, ui, index);
    char left[128], right[128];
    if (teach.split == SplitMode::Models) {
      std::snprintf(left, sizeof left, "Phong  α = %.4g", static_cast<double>(alpha));
      const double e = teach.splitMatched ? matchedBlinnPhongExponent(alpha) : alpha;
      std::snprintf(right, sizeof right,
                    teach.splitMatched ? tr("Blinn-Phong  e = %.4g (matched)") : "Blinn-Phong  e = %.4g", e);
    } else {
      std::snprintf(left, sizeof left, "%s", tr("Per vertex (Gouraud)"));
      std::snprintf(right, sizeof right, "%s", tr("Per fragment (Phong shading)"));
    }
    const auto more = splitCaptions(left, right, teach.divider, viewport, textHeight);
    labels.insert(labels.end(), more.begin(), more.end());
  }
  return labels;
}

float viewLabelHeight() {
  return ImGui::GetFontSize() * 1.4f;
}

std::vector<ViewRect> viewLabelBoxes(const Scene& scene, const UiState& ui, const TeachState& teach,
                                     const ViewOverlay& view) {
  ImFont* font = ImGui::GetFont();
  const float size = viewLabelHeight();
  const Viewport viewport{std::max(1, static_cast<int>(view.rect.width)),
                          std::max(1, static_cast<int>(view.rect.height))};
  std::vector<ViewRect> boxes;
  for (const ViewLabel& label : viewLabelsFor(scene, ui, teach, view.camera, viewport, size)) {
    const float width = font->CalcTextSizeA(size, 1e30f, 0.0f, label.text.c_str()).x;
    const LabelBox box = labelBox(placeLabel(label, width, size, glm::vec2(view.rect.width, view.rect.height)));
    boxes.push_back(
        ViewRect{view.rect.x + box.min.x, view.rect.y + box.min.y, box.max.x - box.min.x, box.max.y - box.min.y});
  }
  return boxes;
}

void viewLabels(const Scene& scene, const UiState& ui, TeachState& teach, const ViewOverlay& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  ImFont* font = ImGui::GetFont();
  const float size = viewLabelHeight();
  const Viewport viewport{std::max(1, static_cast<int>(view.rect.width)),
                          std::max(1, static_cast<int>(view.rect.height))};
  draw->PushClipRect(ImVec2(view.rect.x, view.rect.y),
                     ImVec2(view.rect.x + view.rect.width, view.rect.y + view.rect.height), true);
  // Placed as labels/label_painter.cpp places them in screenshots (placeLabel).
  for (const ViewLabel& label : viewLabelsFor(scene, ui, teach, view.camera, viewport, size)) {
    const float width = font->CalcTextSizeA(size, 1e30f, 0.0f, label.text.c_str()).x;
    const LabelPlacement placed = placeLabel(label, width, size, glm::vec2(view.rect.width, view.rect.height));
    const ImVec2 at(view.rect.x + placed.topLeft.x, view.rect.y + placed.topLeft.y);
    const ImVec2 extent = font->CalcTextSizeA(placed.height, 1e30f, 0.0f, label.text.c_str());
    draw->AddRectFilled(ImVec2(at.x - kLabelPadX, at.y - kLabelPadY),
                        ImVec2(at.x + extent.x + kLabelPadX, at.y + extent.y + kLabelPadY),
                        IM_COL32(0, 0, 0, kLabelBoxAlpha), kLabelRounding);
    draw->AddText(font, placed.height, at, label.colour, label.text.c_str());
  }
  draw->PopClipRect();

  // The split view's divider to drag.
  if (teach.split == SplitMode::Off) {
    return;
  }
  const float x = view.rect.x + teach.divider * view.rect.width;
  const float grip = ImGui::GetFontSize() * 0.8f;
  ImGui::SetNextWindowPos(ImVec2(x - grip, view.rect.y));
  ImGui::SetNextWindowSize(ImVec2(2.0f * grip, view.rect.height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("##split-divider", nullptr, flags)) {
    ImGui::InvisibleButton("divider", ImVec2(2.0f * grip, view.rect.height));
    const bool active = ImGui::IsItemActive();
    const bool hovered = ImGui::IsItemHovered();
    if (active && view.rect.width > 0.0f) {
      teach.divider = std::clamp(teach.divider + ImGui::GetIO().MouseDelta.x / view.rect.width, 0.0f, 1.0f);
    }
    if (active || hovered) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    }
    ImDrawList* d = ImGui::GetWindowDrawList();
    const ImU32 colour = active || hovered ? IM_COL32(255, 220, 80, 255) : IM_COL32(255, 255, 255, 200);
    d->AddLine(ImVec2(x, view.rect.y), ImVec2(x, view.rect.y + view.rect.height), colour, 2.0f);
    d->AddCircleFilled(ImVec2(x, view.rect.y + view.rect.height * 0.5f), grip * 0.6f, colour);
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

}  // namespace lightlab

// The shininess explorer: the specular term against angle, several α
// overlaid, the matched Blinn-Phong exponent, the half-intensity width; and
// the lobe around the mirror direction as a polar plot.
#include "ui/panels.hpp"
#include "ui/teach_panels.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/ui_ranges.hpp"
#include "ui/widgets.hpp"

#include "labels/number_text.hpp"
#include "lightlab/exponent_match.hpp"
#include "lightlab/parameters.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace lightlab {

using i18n::tr;

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kBroadExamples[] = {5.0f, 20.0f, 50.0f};
constexpr float kMetalExamples[] = {100.0f, 250.0f, 500.0f};
// The plots' inks are the theme's (ui/theme_colours.hpp): white curves on
// the dark panels, black ones on the projector's light panels.
ImU32 ink(ImVec4 ThemeColours::*which) {
  return theme::u32(theme::colours().*which);
}

float power(float s, float e) {
  if (e <= 0.0f) {
    return 1.0f;
  }
  return s > 0.0f ? std::pow(s, e) : 0.0f;
}

// Phong's (cos φ)^α and Blinn-Phong's (cos φ/2)^e at φ, the angle between r
// and v, in the coplanar case (ψ = φ/2).
float phongAt(float phiDeg, float alpha) {
  return power(std::cos(glm::radians(phiDeg)), alpha);
}
float blinnAt(float phiDeg, float e) {
  return power(std::cos(glm::radians(phiDeg) * 0.5f), e);
}

struct Plot {
  ImVec2 origin;  // bottom-left, screen
  ImVec2 size;
  float maxDeg;
  ImVec2 at(float deg, float value) const {
    return ImVec2(origin.x + size.x * deg / maxDeg, origin.y - size.y * value);
  }
};

void curve(ImDrawList* draw, const Plot& plot, float (*f)(float, float), float exponent, ImU32 colour,
           float thickness) {
  std::vector<ImVec2> points;
  constexpr int kSteps = 240;
  for (int i = 0; i <= kSteps; ++i) {
    const float deg = plot.maxDeg * static_cast<float>(i) / kSteps;
    points.push_back(plot.at(deg, f(deg, exponent)));
  }
  draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, thickness);
}

// The width legendEntry takes for `text`.
float legendWidth(const char* text) {
  return ImGui::GetTextLineHeight() * 1.7f + ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize(text).x;
}

void legendEntry(ImU32 colour, const char* text) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddLine(ImVec2(p.x, p.y + h * 0.5f), ImVec2(p.x + h * 1.5f, p.y + h * 0.5f), colour,
                                      3.0f);
  ImGui::Dummy(ImVec2(h * 1.7f, h));
  ImGui::SameLine();
  ImGui::TextUnformatted(text);
}

// The specular term against φ: examples, the current α, Blinn-Phong with the
// same exponent and with the matched one, the half-intensity width.
void anglePlot(float alpha, bool examples, bool zoom) {
  const double phi0 = alpha > 0.0f ? glm::degrees(phongHalfIntensityAngle(alpha)) : 90.0;
  const auto matched = static_cast<float>(matchedBlinnPhongExponent(alpha));
  float maxDeg = 90.0f;
  if (zoom) {
    maxDeg = std::clamp(static_cast<float>(phi0) * 4.0f, 2.0f, 90.0f);
  }
  const float font = ImGui::GetFontSize();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float width = std::max(font * 16.0f, avail.x - font * 2.5f);
  const float height = width * 0.5f;
  const ImVec2 top = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const Plot plot{ImVec2(top.x + font * 2.5f, top.y + height + font * 0.5f), ImVec2(width, height), maxDeg};
  // Grid and axes.
  const float tickStep = maxDeg > 45.0f ? 15.0f : (maxDeg > 20.0f ? 5.0f : (maxDeg > 8.0f ? 2.0f : 0.5f));
  for (float d = 0.0f; d <= maxDeg + 1e-3f; d += tickStep) {
    draw->AddLine(plot.at(d, 0.0f), plot.at(d, 1.0f), ink(&ThemeColours::plotGrid));
    char label[16];
    std::snprintf(label, sizeof label, tickStep < 1.0f ? "%.1f°" : "%.0f°", static_cast<double>(d));
    const ImVec2 at = plot.at(d, 0.0f);
    draw->AddText(ImVec2(at.x - font * 0.6f, at.y + 2.0f), ink(&ThemeColours::plotAxis), label);
  }
  for (float v : {0.25f, 0.5f, 0.75f, 1.0f}) {
    draw->AddLine(plot.at(0.0f, v), plot.at(maxDeg, v),
                  v == 0.5f ? ink(&ThemeColours::plotGridHalf) : ink(&ThemeColours::plotGrid));
    char label[16];
    std::snprintf(label, sizeof label, "%.2g", static_cast<double>(v));
    const ImVec2 at = plot.at(0.0f, v);
    draw->AddText(ImVec2(at.x - font * 2.2f, at.y - font * 0.5f), ink(&ThemeColours::plotAxis), label);
  }
  draw->AddLine(plot.at(0.0f, 0.0f), plot.at(maxDeg, 0.0f), ink(&ThemeColours::plotAxis));
  draw->AddLine(plot.at(0.0f, 0.0f), plot.at(0.0f, 1.0f), ink(&ThemeColours::plotAxis));
  draw->PushClipRect(plot.at(0.0f, 1.05f), plot.at(maxDeg, -0.01f), true);
  if (examples) {
    for (float e : kBroadExamples) {
      curve(draw, plot, phongAt, e, ink(&ThemeColours::plotBroad), 1.5f);
    }
    for (float e : kMetalExamples) {
      curve(draw, plot, phongAt, e, ink(&ThemeColours::plotMetals), 1.5f);
    }
  }
  curve(draw, plot, blinnAt, alpha, ink(&ThemeColours::plotBlinnSame), 2.0f);
  curve(draw, plot, blinnAt, matched, ink(&ThemeColours::plotMatched), 4.0f);
  curve(draw, plot, phongAt, alpha, ink(&ThemeColours::plotPhong), 2.0f);
  // Half-intensity: where Phong (and the matched Blinn-Phong) fall to 1/2.
  const auto half = static_cast<float>(phi0);
  if (half <= maxDeg) {
    draw->AddLine(plot.at(half, 0.0f), plot.at(half, 0.5f), ink(&ThemeColours::plotHalfWidth), 2.0f);
    draw->AddCircleFilled(plot.at(half, 0.5f), 4.0f, ink(&ThemeColours::plotHalfWidth));
    char text[64];
    std::snprintf(text, sizeof text, tr("φ½ = %.2f°  (width %.2f°)"), phi0, 2.0 * phi0);
    const ImVec2 at = plot.at(half, 0.5f);
    // Right of the point, or left of it where the caption would run past the plot's edge.
    const float textWidth = ImGui::CalcTextSize(text).x;
    const float x = at.x + 6.0f + textWidth <= plot.origin.x + plot.size.x
                        ? at.x + 6.0f
                        : std::max(plot.origin.x, at.x - 6.0f - textWidth);
    draw->AddText(ImVec2(x, at.y - font * 1.2f), ink(&ThemeColours::plotHalfWidth), text);
  }
  draw->PopClipRect();
  ImGui::Dummy(ImVec2(width + font * 2.5f, height + font * 1.8f));
  ImGui::TextDisabled("%s", tr("x: φ, the angle between r and v (coplanar: ψ = angle(n, h) = φ/2)"));
  char text[160];
  std::snprintf(text, sizeof text, "Phong (r·v)^α, α = %.4g", static_cast<double>(alpha));
  legendEntry(ink(&ThemeColours::plotPhong), text);
  legendEntry(ink(&ThemeColours::plotBlinnSame), tr("Blinn-Phong (n·h)^α, same exponent: broader"));
  std::snprintf(text, sizeof text, tr("Blinn-Phong (n·h)^e', matched e' = %.4g"), static_cast<double>(matched));
  legendEntry(ink(&ThemeColours::plotMatched), text);
  if (examples) {
    legendEntry(ink(&ThemeColours::plotBroad), tr("α = 5, 20, 50: broad highlights (< 100)"));
    legendEntry(ink(&ThemeColours::plotMetals), tr("α = 100, 250, 500: metals"));
  }
}

// The lobe in the plane of n and l: the surface horizontal, n up, l to the
// left, r to the right; the radius in direction d is the specular term if the
// eye were there. The actual v is projected into the plane.
void polarPlot(const ProbeReading& reading, std::size_t lightIndex, float exponent, LightingModel model) {
  const float font = ImGui::GetFontSize();
  const float width = std::max(font * 16.0f, ImGui::GetContentRegionAvail().x);
  const float radius = width * 0.42f;
  const ImVec2 top = ImGui::GetCursorScreenPos();
  const ImVec2 centre(top.x + width * 0.5f, top.y + radius + font * 1.5f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImGui::Dummy(ImVec2(width, radius + font * 2.0f));
  if (lightIndex >= reading.lights.size()) {
    return;
  }
  if (model == LightingModel::Phong) {
    legendEntry(ink(&ThemeColours::plotPhong), tr("Phong lobe (r·d)^α"));
    widgets::sameLineOrWrap(legendWidth(tr("Blinn-Phong, matched e'")));
    legendEntry(ink(&ThemeColours::plotMatched), tr("Blinn-Phong, matched e'"));
  } else {
    legendEntry(ink(&ThemeColours::plotBlinnSame), tr("Blinn-Phong lobe (n·h(d))^e"));
  }
  const LightContribution& c = reading.lights[lightIndex].c;
  const glm::vec3 n = reading.shading.n;
  glm::vec3 e2 = c.l - glm::dot(c.l, n) * n;
  if (glm::length(e2) < 1e-5f) {
    // l along n: any tangent will do.
    e2 = glm::cross(n, std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
  }
  e2 = glm::normalize(e2);
  // Screen position of unit direction d: x = −(d·e2) (l goes left), y = d·n up.
  const auto screen = [&](const glm::vec3& d, float length) {
    return ImVec2(centre.x - radius * length * glm::dot(d, e2), centre.y - radius * length * glm::dot(d, n));
  };
  draw->AddLine(ImVec2(centre.x - radius * 1.05f, centre.y), ImVec2(centre.x + radius * 1.05f, centre.y),
                ink(&ThemeColours::plotAxis), 2.0f);
  for (float f : {0.25f, 0.5f, 0.75f, 1.0f}) {
    draw->PathArcTo(centre, radius * f, kPi, 2.0f * kPi, 48);
    draw->PathStroke(ink(&ThemeColours::plotGrid), ImDrawFlags_None, 1.0f);
  }
  const auto lobe = [&](LightingModel m, float e, ImU32 colour, float thickness) {
    std::vector<ImVec2> points;
    for (int i = 0; i <= 180; ++i) {
      const float t = glm::radians(static_cast<float>(i) - 90.0f);
      const glm::vec3 d = std::cos(t) * n - std::sin(t) * e2;
      float s;
      if (m == LightingModel::Phong) {
        s = std::max(glm::dot(c.r, d), 0.0f);
      } else {
        s = std::max(glm::dot(n, glm::normalize(c.l + d)), 0.0f);
      }
      const float value = c.nDotL > 0.0f ? power(s, e) : 0.0f;
      points.push_back(screen(d, value));
    }
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, thickness);
  };
  if (model == LightingModel::Phong) {
    lobe(LightingModel::BlinnPhong, static_cast<float>(matchedBlinnPhongExponent(exponent)),
         ink(&ThemeColours::plotMatched), 1.5f);
    lobe(LightingModel::Phong, exponent, ink(&ThemeColours::plotPhong), 2.5f);
  } else {
    lobe(LightingModel::BlinnPhong, exponent, ink(&ThemeColours::plotBlinnSame), 2.5f);
  }
  const auto arrow = [&](const glm::vec3& d, ImU32 colour, const char* name) {
    const ImVec2 tip = screen(d, 1.1f);
    draw->AddLine(centre, tip, colour, 3.0f);
    draw->AddCircleFilled(tip, 4.0f, colour);
    draw->AddText(ImVec2(tip.x + 4.0f, tip.y - font), colour, name);
  };
  arrow(n, ink(&ThemeColours::vectorN), "n");
  arrow(c.l, ink(&ThemeColours::vectorL), "l");
  arrow(glm::normalize(c.r), ink(&ThemeColours::vectorR), "r");
  glm::vec3 v = reading.shading.v;
  const glm::vec3 inPlane = glm::dot(v, n) * n + glm::dot(v, e2) * e2;
  const float outOfPlane = glm::degrees(std::asin(std::clamp(glm::length(v - inPlane), 0.0f, 1.0f)));
  if (glm::length(inPlane) > 1e-4f) {
    arrow(glm::normalize(inPlane), ink(&ThemeColours::vectorV), "v");
  }
  ImGui::Text("θ(n,l) = %.1f°   φ(r,v) = %.1f°   ψ(n,h) = %.1f°", displayed(c.angleNLDeg(), 1),
              displayed(c.angleRVDeg(), 1), displayed(c.angleNHDeg(), 1));
  ImGui::Text(tr("spec at v = %.4f   (v is %.1f° out of the plane of n and l)"), displayed(c.specularPower, 4),
              displayed(outOfPlane, 1));
}

}  // namespace

bool shininessExplorerWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area) {
  if (!teach.explorerOpen) {
    return false;
  }
  bool changed = false;
  const float font = ImGui::GetFontSize();
  const char* title = trLabel("Shininess explorer");
  const int flags = placeToolWindow(title, area, font * 27.0f, font * 46.0f);
  // The plots take the width they are given, so the width is fixed (its
  // legend fits in it) and only the height follows the content.
  ImGui::SetNextWindowContentSize(ImVec2(font * 25.0f, 0.0f));
  if (ImGui::Begin(title, &teach.explorerOpen, flags)) {
    widgets::windowHeading(tr("Shininess explorer"), &teach.explorerOpen);
    ImGui::PushTextWrapPos(0.0f);  // at the fixed content width: long captions wrap, never cut
    const std::size_t index =
        static_cast<std::size_t>(std::clamp(ui.selectedObject, 0, static_cast<int>(scene.objects.size()) - 1));
    const widgets::SliderBand bands[] = {
        {ui_ranges::kShininessSlider.min, parameters::kBroadHighlightBelow, tr("broad < 100"),
         ink(&ThemeColours::bandBroad)},
        {parameters::kMetalsFrom, parameters::kMetalsTo, tr("metals 100–500"), ink(&ThemeColours::bandMetals)},
    };
    float alpha = phongShininess(scene, ui, index);
    ImGui::PushItemWidth(-font * 7.5f);
    if (widgets::logSlider(trLabel("α shininess"), &alpha, ui_ranges::kShininessSlider, bands)) {
      setPhongShininess(scene, ui, index, alpha);
      changed = true;
    }
    ImGui::PopItemWidth();
    widgets::checkbox(trLabel("Example α"), &teach.explorerExamples);
    widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Zoom to the lobe")));
    widgets::checkbox(trLabel("Zoom to the lobe"), &teach.explorerZoom);
    anglePlot(alpha, teach.explorerExamples, teach.explorerZoom);
    ImGui::Separator();
    ImGui::TextUnformatted(teach.probe ? tr("The lobe around r, for the light and view at the probe")
                                       : tr("The lobe around r, for the light and view at the object's centre"));
    if (teach.lobeReading) {
      const float exponent = scene.objects[teach.lobeReading->anchor.object].material.shininess;
      polarPlot(*teach.lobeReading, static_cast<std::size_t>(std::max(0, teach.probeLight)), exponent,
                scene.lighting.model);
    } else {
      ImGui::TextDisabled("%s", tr("(the selected object is not in view)"));
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  return changed;
}

}  // namespace lightlab

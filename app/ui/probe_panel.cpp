// The vector probe's read-out: the contract's equation at one surface point,
// each term with the numbers in use, summed to the pixel's RGB.
#include "ui/teach_panels.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "labels/number_text.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace lightlab {

using i18n::tr;

namespace {

// The read-out's lines wrap at this many font heights, narrow enough for
// the window to open beside the object.
constexpr float kWrapFonts = 24.0f;

// One line of the read-out: drawn, and when `spoken` (in the window, not
// the hover tooltip) text for a screen reader too. `format` may be a
// translation (tr keeps its conversions).
[[gnu::format(printf, 2, 3)]] void line(bool spoken, const char* format, ...) {
  char text[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  if (spoken) {
    widgets::text(text);
  } else {
    ImGui::TextUnformatted(text);
  }
}

// SameLine() when an item `nextWidth` wide still ends within `rowWidth` of
// the window's left content edge (the window is sized to its content: its
// own edge is no limit), else the next item starts a row.
void sameLineWithin(float nextWidth, float rowWidth) {
  const float end = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x + nextWidth;
  if (end <= ImGui::GetCursorStartPos().x + rowWidth) {
    ImGui::SameLine();
  }
}

void vec3Text(const char* label, const glm::vec3& v, bool spoken) {
  char value[96];
  std::snprintf(value, sizeof value, "(%.3f, %.3f, %.3f)", displayed(v.x, 3), displayed(v.y, 3), displayed(v.z, 3));
  // A line too long for the window's wrap width breaks before the vector,
  // never inside it (ImGui would break at the decimal point).
  const float wrapAt = ImGui::GetWindowPos().x + ImGui::GetCursorStartPos().x + kWrapFonts * ImGui::GetFontSize();
  const float width = ImGui::CalcTextSize(label).x + ImGui::CalcTextSize(" = ").x + ImGui::CalcTextSize(value).x;
  if (ImGui::GetCursorScreenPos().x + width <= wrapAt) {
    line(spoken, "%s = %s", label, value);
    return;
  }
  line(spoken, "%s =", label);
  ImGui::Indent();
  line(spoken, "%s", value);
  ImGui::Unindent();
}

void legend() {
  struct Entry {
    char name;
    ImVec4 colour;
    const char* what;
  };
  // The hues of probeArrows (render/surface_probe.cpp), in the theme's inks.
  const ThemeColours& c = theme::colours();
  // TRANSLATORS: the legend of the probe's arrows: n normal, l to the light, v to the eye, r, h.
  const Entry entries[] = {{'n', c.vectorN, tr("normal")},
                           {'l', c.vectorL, tr("to light")},
                           {'v', c.vectorV, tr("to eye")},
                           {'r', c.vectorR, tr("mirror of l")},
                           {'h', c.vectorH, tr("halfway")}};
  for (const Entry& e : entries) {
    char text[96];
    std::snprintf(text, sizeof text, "%c %s", e.name, e.what);
    if (&e != entries) {
      widgets::sameLineIfFits(text, ImGui::GetFontSize() * kWrapFonts);
    }
    ImGui::TextColored(e.colour, "%s", text);
  }
}

// The whole read-out; `compact` leaves out the vectors (for the tooltip).
void readout(const Scene& scene, const ProbeReading& r, bool compact) {
  const bool spoken = !compact;
  const bool phong = r.model == LightingModel::Phong;
  line(spoken, tr("Object %zu, world point (%.3f, %.3f, %.3f)"), r.anchor.object + 1, displayed(r.position.x, 3),
       displayed(r.position.y, 3), displayed(r.position.z, 3));
  if (!compact) {
    vec3Text("n", r.shading.n, spoken);
    vec3Text("v", r.shading.v, spoken);
  }
  for (std::size_t i = 0; i < r.lights.size(); ++i) {
    const ProbeLightTerms& t = r.lights[i];
    const LightContribution& c = t.c;
    const Light& light = scene.lights[i];
    ImGui::Separator();
    line(spoken, light.type == LightType::Point ? tr("Light %zu (point)") : tr("Light %zu (directional)"), i + 1);
    ImGui::Indent();
    if (light.type == LightType::Point) {
      line(spoken, "d = %.3f   att = 1/(%.3g + %.3g·d + %.3g·d²) = %.4f", static_cast<double>(c.distance),
           static_cast<double>(light.attenuation.x), static_cast<double>(light.attenuation.y),
           static_cast<double>(light.attenuation.z), static_cast<double>(c.attenuation));
    } else {
      line(spoken, "%s", tr("directional: att = 1"));
    }
    if (!compact) {
      vec3Text("l", c.l, spoken);
      vec3Text(phong ? "r" : "h", phong ? c.r : c.h, spoken);
    }
    line(spoken, "n·l = %.4f (θ = %.1f°)   r·v = %.4f (φ = %.1f°)   n·h = %.4f (ψ = %.1f°)", displayed(c.nDotL, 4),
         displayed(c.angleNLDeg(), 1), displayed(c.rDotV, 4), displayed(c.angleRVDeg(), 1), displayed(c.nDotH, 4),
         displayed(c.angleNHDeg(), 1));
    vec3Text("ka·La", t.kaLa, spoken);
    vec3Text("kd·Ld·max(n·l,0)", t.kdLdDiffuse, spoken);
    char spec[128];
    if (c.nDotL > 0.0f) {
      std::snprintf(spec, sizeof spec, "ks·Ls·max(%s,0)^%s  [%.4f^%.4g = %.4f%s]", phong ? "r·v" : "n·h",
                    phong ? "α" : "e", displayed(c.specularBase, 4), static_cast<double>(r.shininess),
                    displayed(c.specularPower, 4), r.specularScale != 1.0f ? tr(", × energy factor") : "");
    } else {
      std::snprintf(spec, sizeof spec, "%s", tr("ks·Ls·spec  [n·l ≤ 0: no highlight]"));
    }
    vec3Text(spec, t.ksLsSpecular, spoken);
    if (r.specularScale != 1.0f) {
      line(spoken, tr("energy normalisation × %.4f"), static_cast<double>(r.specularScale));
    }
    vec3Text(tr("ka·La + att·(diffuse + specular)"), t.total, spoken);
    ImGui::Unindent();
  }
  ImGui::Separator();
  vec3Text("Σ", r.shading.unclamped, spoken);
  if (r.perVertex) {
    ImGui::TextColored(theme::colours().warningText, "%s",
                       tr("Per-vertex shading: the pixel is not Σ at this point but"));
    line(spoken, tr("b0·c0 + b1·c1 + b2·c2, b = (%.3f, %.3f, %.3f), the equation at the triangle's corners:"),
         displayed(r.anchor.barycentric.x, 3), displayed(r.anchor.barycentric.y, 3),
         displayed(r.anchor.barycentric.z, 3));
    for (std::size_t k = 0; k < 3; ++k) {
      char label[8];
      std::snprintf(label, sizeof label, "c%zu", k);
      vec3Text(label, r.vertexColours[k], spoken);
    }
  }
  line(spoken, "clamp → (%.4f, %.4f, %.4f)", displayed(r.pixelColour.x, 4), displayed(r.pixelColour.y, 4),
       displayed(r.pixelColour.z, 4));
  const ImVec4 swatch(r.pixelColour.x, r.pixelColour.y, r.pixelColour.z, 1.0f);
  ImGui::ColorButton("##pixel", swatch, ImGuiColorEditFlags_NoTooltip);
  ImGui::SameLine();
  line(spoken, "pixel = round(255·c) = (%d, %d, %d)", r.pixel[0], r.pixel[1], r.pixel[2]);
}

}  // namespace

void probeWindow(const Scene& scene, TeachState& teach, const ToolWindowArea& area) {
  if (!teach.probeOpen) {
    return;
  }
  const float font = ImGui::GetFontSize();
  const char* title = trLabel("Vector probe");
  const int flags = placeToolWindow(title, area, font * 30.0f, font * (teach.probeReading ? 30.0f : 8.0f));
  if (ImGui::Begin(title, &teach.probeOpen, flags)) {
    widgets::windowHeading(tr("Vector probe"), &teach.probeOpen);
    // Every line wraps at a width of its own (a window sized to its content
    // has no width to wrap at until the text gives it one), narrow enough
    // for the window to open beside the object.
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + font * kWrapFonts);
    ImGui::TextWrapped("%s", tr("Click a point on an object: its vectors are drawn there and the equation is written "
                                "out with the current numbers. It follows the surface point as the object moves."));
    legend();
    widgets::checkbox(trLabel("Read-out under the mouse"), &teach.hoverReadout);
    if (scene.lights.size() > 1) {
      sameLineWithin(font * 6.0f + ImGui::GetStyle().ItemInnerSpacing.x +
                         ImGui::CalcTextSize(trLabel("Arrows for light"), nullptr, true).x,
                     font * kWrapFonts);
      ImGui::SetNextItemWidth(font * 6.0f);
      int light = teach.probeLight + 1;
      if (widgets::intSlider(trLabel("Arrows for light"), &light, 1, static_cast<int>(scene.lights.size()))) {
        teach.probeLight = light - 1;
      }
    }
    teach.probeLight = std::clamp(teach.probeLight, 0, static_cast<int>(scene.lights.size()) - 1);
    if (widgets::button(trLabel("Place nearest the view's centre"))) {
      teach.probeAtCentreRequested = true;
    }
    widgets::tooltip(tr("Without the mouse: Ctrl+arrows turn the camera to bring another point to the centre"));
    if (teach.probe) {
      sameLineWithin(widgets::buttonWidth(trLabel("Remove the probe")), font * kWrapFonts);
    }
    if (teach.probe && widgets::button(trLabel("Remove the probe"))) {
      teach.probe.reset();
      teach.probeReading.reset();
    }
    ImGui::Separator();
    if (teach.probeReading) {
      readout(scene, *teach.probeReading, false);
    } else if (teach.probe) {
      ImGui::TextDisabled("%s", tr("The probed point is gone (mesh changed or object removed)."));
    } else {
      ImGui::TextDisabled("%s", tr("No point probed yet."));
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void hoverTooltip(const Scene& scene, const TeachState& teach) {
  if (!teach.probeOpen || !teach.hoverReadout || !teach.hoverReading) {
    return;
  }
  ImGui::BeginTooltip();
  readout(scene, *teach.hoverReading, true);
  ImGui::EndTooltip();
}

}  // namespace lightlab

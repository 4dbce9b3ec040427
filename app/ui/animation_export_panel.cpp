#include "ui/animation_export_panel.hpp"
#include "ui/legible_slider.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"

#include "ui/ui_state.hpp"
#include "ui/widgets.hpp"

#include "lightlab/parameters.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace lightlab {

namespace {

using Parameter = AnimationExportUi::Parameter;

using i18n::tr;

constexpr const char* kParameterNames[] = {
    i18n::trNoop("Shininess α (selected object)"), i18n::trNoop("k_s (selected object)"),
    i18n::trNoop("Light position (orbit)"),        i18n::trNoop("Camera (orbit)"),
    i18n::trNoop("Attenuation a (constant)"),      i18n::trNoop("Attenuation b (linear)"),
    i18n::trNoop("Attenuation c (quadratic)"),     i18n::trNoop("Key path")};
constexpr const char* kFormatNames[] = {"MP4 (H.264)", "WebM (VP9)", "GIF", i18n::trNoop("PNG frames")};

// A table's names in the current language, for ImGui::Combo.
template <std::size_t N>
std::array<const char*, N> translated(const char* const (&names)[N]) {
  std::array<const char*, N> shown{};
  for (std::size_t i = 0; i < N; ++i) {
    shown[i] = tr(names[i]);
  }
  return shown;
}

// Before a combo of `names`: the item width, or more where the longest name
// would be cut off (a translation longer than the English).
template <std::size_t N>
void widenForCombo(const std::array<const char*, N>& names) {
  float widest = 0.0f;
  for (const char* n : names) {
    widest = std::max(widest, ImGui::CalcTextSize(n).x);
  }
  const float needed = widest + ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().FramePadding.x;
  ImGui::SetNextItemWidth(std::max(ImGui::CalcItemWidth(), needed));
}

std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
  return text;
}

bool isOrbit(Parameter p) {
  return p == Parameter::LightOrbit || p == Parameter::CameraOrbit;
}

int attenuationIndex(Parameter p) {
  return p == Parameter::AttenuationA ? 0 : p == Parameter::AttenuationB ? 1 : 2;
}

bool usesLight(Parameter p) {
  return p == Parameter::LightOrbit || p == Parameter::AttenuationA || p == Parameter::AttenuationB ||
         p == Parameter::AttenuationC;
}

}  // namespace

AnimationSpecs animationSpecsFor(const AnimationExportUi& ui, int selectedObject) {
  AnimationSpecs specs;
  const std::string range = number(ui.from) + ".." + number(ui.to) + (ui.logSteps ? ":log" : "");
  const std::string object = "objects[" + std::to_string(selectedObject) + "].material.";
  const std::string light = "lights[" + std::to_string(ui.light) + "].";
  switch (ui.parameter) {
    case Parameter::Shininess: specs.animate.push_back(object + "shininess=" + range); break;
    case Parameter::Specular:
      for (int c = 0; c < 3; ++c) {
        specs.animate.push_back(object + "ks[" + std::to_string(c) + "]=" + range);
      }
      break;
    case Parameter::LightOrbit: specs.orbit.push_back("light:" + std::to_string(ui.light)); break;
    case Parameter::CameraOrbit: specs.orbit.emplace_back("camera"); break;
    case Parameter::AttenuationA:
    case Parameter::AttenuationB:
    case Parameter::AttenuationC:
      specs.animate.push_back(light + "attenuation[" + std::to_string(attenuationIndex(ui.parameter)) + "]=" + range);
      break;
    case Parameter::KeyPath: specs.animate.push_back(ui.keyPath + "=" + range); break;
  }
  return specs;
}

void setAnimationDefaults(AnimationExportUi& ui, const Scene& scene, int selectedObject) {
  const bool haveObject = selectedObject >= 0 && static_cast<std::size_t>(selectedObject) < scene.objects.size();
  const bool haveLight = ui.light >= 0 && static_cast<std::size_t>(ui.light) < scene.lights.size();
  ui.logSteps = false;
  switch (ui.parameter) {
    case Parameter::Shininess: {
      const float alpha = haveObject ? scene.objects[selectedObject].material.shininess : 1.0f;
      ui.from = std::max(1.0f, alpha);
      ui.to = ui.from < 1000.0f ? 1000.0f : 1.0f;
      ui.logSteps = true;
      break;
    }
    case Parameter::Specular: {
      ui.from = haveObject ? scene.objects[selectedObject].material.ks.x : 1.0f;
      ui.to = ui.from > 0.5f ? parameters::kReflectance.min : parameters::kReflectance.max;
      break;
    }
    case Parameter::AttenuationA:
    case Parameter::AttenuationB:
    case Parameter::AttenuationC: {
      ui.from = haveLight ? scene.lights[ui.light].attenuation[attenuationIndex(ui.parameter)] : 0.0f;
      ui.to = ui.from < parameters::kAttenuation.max ? parameters::kAttenuation.max : parameters::kAttenuation.min;
      break;
    }
    case Parameter::LightOrbit:
    case Parameter::CameraOrbit:
    case Parameter::KeyPath: break;
  }
}

void animationExportWindow(const Scene& scene, int selectedObject, AnimationExportUi& ui, UiActions& actions) {
  if (!ui.open) {
    return;
  }
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(screen->WorkPos.x + screen->WorkSize.x * 0.5f, screen->WorkPos.y + screen->WorkSize.y * 0.5f),
      ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.5f));
  // No close button while running (Cancel is the way out). Sized to its contents, so the progress bar and a message are
  // never scrolled away.
  if (!ImGui::Begin(trLabel("Export animation"), ui.running ? nullptr : &ui.open,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  widgets::keepWindowOnScreen();  // as it grows (a message, presentation mode's larger font)
  ImGui::PushItemWidth(ImGui::GetFontSize() * 16.0f);
  ImGui::BeginDisabled(ui.running);
  int parameter = static_cast<int>(ui.parameter);
  const auto parameterNames = translated(kParameterNames);
  widenForCombo(parameterNames);
  if (ImGui::Combo(trLabel("Parameter"), &parameter, parameterNames.data(), static_cast<int>(parameterNames.size()))) {
    ui.parameter = static_cast<Parameter>(parameter);
    setAnimationDefaults(ui, scene, selectedObject);
  }
  if (usesLight(ui.parameter)) {
    const int lights = static_cast<int>(scene.lights.size());
    if (widgets::legibleSliderInt(trLabel("Light"), &ui.light, 0, std::max(0, lights - 1))) {
      setAnimationDefaults(ui, scene, selectedObject);
    }
  }
  if (ui.parameter == Parameter::KeyPath) {
    ImGui::InputTextWithHint(trLabel("Key path"), "objects[0].material.shininess", &ui.keyPath);
  }
  if (isOrbit(ui.parameter)) {
    ImGui::TextDisabled("%s", tr("Once around, about the vertical (light) or the camera's up"));
  } else {
    float range[2] = {ui.from, ui.to};
    if (ImGui::InputFloat2(trLabel("From, to"), range, "%g")) {
      ui.from = range[0];
      ui.to = range[1];
    }
    ImGui::Checkbox(trLabel("Logarithmic steps (equal ratios)"), &ui.logSteps);
  }
  int timing[2] = {ui.frames, ui.fps};
  if (ImGui::InputInt2(trLabel("Frames, per second"), timing)) {
    ui.frames = timing[0];
    ui.fps = timing[1];
  }
  int size[2] = {ui.width, ui.height};
  ImGui::BeginDisabled(!ui.customSize);
  if (ImGui::InputInt2("##size", size)) {
    ui.width = std::max(1, size[0]);
    ui.height = std::max(1, size[1]);
  }
  ImGui::EndDisabled();
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::Checkbox(trLabel("Width × height"), &ui.customSize);
  widgets::tooltip(tr("Off: the view's size"));
  int format = static_cast<int>(ui.format);
  const auto formatNames = translated(kFormatNames);
  widenForCombo(formatNames);
  if (ImGui::Combo(trLabel("Format"), &format, formatNames.data(), static_cast<int>(formatNames.size()))) {
    ui.format = static_cast<AnimationExportUi::Format>(format);
  }
  ImGui::Checkbox(trLabel("Labels (α under each object)"), &ui.labels);
  const char* outputHint = tr("lightlab-DATE-TIME in the screenshot folder");
  // Wide enough for its hint (what an empty field does) in every language.
  ImGui::SetNextItemWidth(
      std::max(ImGui::CalcItemWidth(), ImGui::CalcTextSize(outputHint).x + 2.0f * ImGui::GetStyle().FramePadding.x));
  ImGui::InputTextWithHint(trLabel("Output"), outputHint, &ui.output);
  widgets::tooltip(
      tr("A file (.mp4, .webm, .gif) or, for PNG frames, a folder; empty: a new name that "
         "overwrites nothing, in the screenshot folder"));
  ImGui::EndDisabled();

  if (!ui.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, theme::colours().errorText);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(ui.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }
  if (ui.running) {
    ImGui::ProgressBar(ui.progress, ImVec2(ImGui::GetFontSize() * 24.0f, 0.0f), ui.status.c_str());
    if (ImGui::Button(trLabel("Cancel"))) {
      actions.cancelAnimationExport = true;
    }
  } else if (ImGui::Button(trLabel("Export"))) {
    actions.startAnimationExport = true;
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace lightlab

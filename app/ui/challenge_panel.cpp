#include "ui/challenge_panel.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace lightlab {

namespace {

// The "Yours - Matched!" caption over the view: on its own black box, so
// the same green in every theme (the panel's "Matched!" is the theme's).
const ImVec4 kMatchedGreen(0.35f, 0.9f, 0.4f, 1.0f);

// Writes `value` at the parameter's key path, by the scene file's rules
// (the slider keeps to the range, the rules keep the scene valid).
bool setParameter(Scene& scene, const ChallengeParameter& p, glm::vec3 value) {
  const SceneParseResult r = parseScene(sceneToJson(scene, JsonLayout::Compact), "challenge",
                                        {parameterOverride(p.keyPath, p.components, value)});
  if (!r.ok() || *r.scene == scene) {
    return false;
  }
  scene = *r.scene;
  return true;
}

// Wide ranges (α, e) by tenths, narrow ones (a position, a, b, c) by thousandths:
// every hidden value a built-in has is a slider position.
const char* formatFor(const ChallengeParameter& p) {
  return p.max - p.min >= 100.0f ? "%.1f" : "%.3f";
}

std::string valueText(const ChallengeParameter& p, glm::vec3 v) {
  char buffer[96];
  const char* f = p.max - p.min >= 100.0f ? "%.1f" : "%.3g";
  std::string text;
  for (int i = 0; i < p.components; ++i) {
    std::snprintf(buffer, sizeof buffer, f, static_cast<double>(v[i]));
    text += (i ? ", " : "") + std::string(buffer);
  }
  return p.components == 3 ? "(" + text + ")" : text;
}

bool parameterSlider(Scene& scene, const ChallengeParameter& p) {
  const std::optional<ParameterValue> now = readParameter(scene, p.keyPath);
  const std::string label = shownText(p.label, p.labelTranslations);  // in the current language
  ImGui::TextUnformatted(label.c_str());
  if (!now) {
    // TRANSLATORS: %s is a challenge parameter's label.
    widgets::textDisabled(formatted(i18n::tr("%s (not in this scene)"), label.c_str()));
    return false;
  }
  glm::vec3 v = now->value;
  ImGui::SetNextItemWidth(-1.0f);
  const bool moved =
      widgets::clampedSlider("##value", label.c_str(), &v, p.components, p.min, p.max, formatFor(p), p.logarithmic);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s\n%s", p.keyPath.c_str(), i18n::tr("Ctrl+click to type a value"));
  }
  return moved && setParameter(scene, p, v);
}

}  // namespace

float challengePanel(Scene& scene, const Challenge& challenge, ChallengePanelState& state, bool presentation, float top,
                     bool* changed) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float font = ImGui::GetFontSize();
  // As the sidebar: in presentation mode at most 30 % of the window.
  const float width =
      presentation ? std::max(font * 12.0f, viewport->Size.x * 0.3f) : std::min(font * 22.0f, viewport->Size.x * 0.45f);
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, viewport->Size.y - top), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("Challenge", nullptr, flags)) {
    widgets::windowHeading(i18n::tr("Challenge: match the target"));
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(i18n::tr("Challenge: match the target"));
    widgets::textDisabled(
        i18n::tr("Move these until your view (right) is the target (left). Nothing else changes the score."));
    ImGui::Separator();
    for (std::size_t i = 0; i < challenge.parameters.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      *changed |= parameterSlider(scene, challenge.parameters[i]);
      ImGui::PopID();
    }
    ImGui::Separator();
    if (state.score) {
      const ChallengeScore& s = *state.score;
      char text[128];
      std::snprintf(text, sizeof text, i18n::tr("%.1f %% within 3/255"), 100.0 * s.shareWithin);
      ImGui::TextUnformatted(i18n::tr("Score"));
      // The share on the bar where it fits there, else on a line under it.
      const bool onBar =
          ImGui::CalcTextSize(text).x + 2.0f * ImGui::GetStyle().FramePadding.x <= ImGui::GetContentRegionAvail().x;
      ImGui::ProgressBar(static_cast<float>(s.shareWithin), ImVec2(-1.0f, 0.0f), onBar ? text : "");
      if (!onBar) {
        ImGui::TextUnformatted(text);
      }
      char spoken[192];
      std::snprintf(spoken, sizeof spoken, i18n::tr("Score: %s"), text);
      widgets::describeAsText(spoken);
      char mean[128];
      std::snprintf(mean, sizeof mean, i18n::tr("Mean difference: %.2f / 255"), s.meanDifference);
      widgets::text(mean);
      if (s.bestShare < 1.0) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled(
            i18n::tr("The target is drawn differently from your scene, so no setting reaches 100 %%; the answer scores "
                     "%.1f %%, and that counts as matched."),
            100.0 * s.bestShare);
        ImGui::PopTextWrapPos();
      }
      if (s.matched()) {
        ImGui::Spacing();
        ImGui::SetWindowFontScale(1.6f);
        ImGui::PushStyleColor(ImGuiCol_Text, theme::colours().successText);
        widgets::announcement(i18n::tr("Matched!"), false);  // said when it appears
        ImGui::PopStyleColor();
        ImGui::SetWindowFontScale(1.0f);
      }
    } else if (!state.problem.empty()) {
      ImGui::PushTextWrapPos(0.0f);
      widgets::text(state.problem);
      ImGui::PopTextWrapPos();
    } else {
      widgets::textDisabled(i18n::tr("Score: measuring..."));
    }
    ImGui::Separator();
    // ###reveal: one button whichever it says.
    const std::string reveal =
        std::string(state.revealed ? i18n::tr("Hide the answer") : i18n::tr("Reveal")) + "###reveal";
    if (widgets::button(reveal.c_str())) {
      state.revealed = !state.revealed;
    }
    if (state.revealed) {
      for (const ChallengeParameter& p : challenge.parameters) {
        ImGui::Bullet();
        widgets::text(shownText(p.label, p.labelTranslations) + " = " + valueText(p, p.hidden));
      }
      if (widgets::button(trLabel("Set these values"))) {
        for (const ChallengeParameter& p : challenge.parameters) {
          *changed |= setParameter(scene, p, p.hidden);
        }
      }
    }
    ImGui::PopTextWrapPos();  // every line wraps at the panel's edge (a translation, presentation's x2)
  }
  const float used = ImGui::GetWindowWidth();
  ImGui::End();
  return used;
}

void challengeCaptions(const ViewRect& view, const ChallengePanelState& state) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float half = view.x + view.width * 0.5f;
  draw->AddLine(ImVec2(half, view.y), ImVec2(half, view.y + view.height), IM_COL32(200, 200, 200, 200), 2.0f);
  const float pad = ImGui::GetFontSize() * 0.4f;
  const bool matched = state.score && state.score->matched();
  const auto caption = [&](float x, const char* text, ImU32 colour) {
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(x + pad, view.y + pad);
    draw->AddRectFilled(ImVec2(at.x - pad * 0.5f, at.y - pad * 0.25f),
                        ImVec2(at.x + size.x + pad * 0.5f, at.y + size.y + pad * 0.25f), IM_COL32(0, 0, 0, 160),
                        pad * 0.5f);
    draw->AddText(at, colour, text);
  };
  caption(view.x, i18n::tr("Target"), IM_COL32(255, 255, 255, 255));
  caption(half, matched ? i18n::tr("Yours - Matched!") : i18n::tr("Yours"),
          matched ? ImGui::ColorConvertFloat4ToU32(kMatchedGreen) : IM_COL32(255, 255, 255, 255));
}

}  // namespace lightlab

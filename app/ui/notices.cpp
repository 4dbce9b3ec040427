#include "ui/notices.hpp"

#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace lightlab {

namespace {
constexpr double kInfoSeconds = 6.0;
constexpr double kFadeSeconds = 1.0;
constexpr double kFadeStep = 1.0 / 30.0;
constexpr std::size_t kMaxShown = 6;
}  // namespace

void Notices::info(std::string text, double now) {
#ifdef __EMSCRIPTEN__
  // In the browser stderr is the console's error stream: information is not an error.
  std::fprintf(stdout, "lightlab: %s\n", text.c_str());
#else
  std::fprintf(stderr, "lightlab: %s\n", text.c_str());
#endif
  m_notices.push_back({std::move(text), false, now, m_nextId++});
  if (m_notices.size() > kMaxShown) {
    m_notices.erase(m_notices.begin());
  }
}

void Notices::error(std::string text, double now) {
  std::fprintf(stderr, "lightlab: error: %s\n", text.c_str());
  m_notices.push_back({std::move(text), true, now, m_nextId++});
  if (m_notices.size() > kMaxShown) {
    m_notices.erase(m_notices.begin());
  }
}

double Notices::secondsToNextChange(double now) const {
  double next = -1.0;
  for (const Notice& n : m_notices) {
    if (n.isError) {
      continue;
    }
    const double age = now - n.shownAt;
    const double wait = age < kInfoSeconds - kFadeSeconds ? (kInfoSeconds - kFadeSeconds) - age : kFadeStep;
    next = next < 0.0 ? wait : std::min(next, wait);
  }
  return next;
}

void Notices::draw(const ViewRect& view, double now) {
  std::erase_if(m_notices, [now](const Notice& n) { return !n.isError && now - n.shownAt >= kInfoSeconds; });
  const float pad = ImGui::GetFontSize() * 0.75f;
  float y = view.y + view.height - pad;
  std::optional<int> closeId;
  // Newest at the bottom, older ones stacked above.
  for (auto it = m_notices.rbegin(); it != m_notices.rend(); ++it) {
    const Notice& n = *it;
    const double age = now - n.shownAt;
    float alpha = 1.0f;
    if (!n.isError && age > kInfoSeconds - kFadeSeconds) {
      alpha = static_cast<float>(std::max(0.0, (kInfoSeconds - age) / kFadeSeconds));
    }
    ImGui::SetNextWindowPos(ImVec2(view.x + pad, y), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.85f * alpha);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(200.0f, view.width - 2 * pad), view.height));
    ImGui::PushStyleVar(ImGuiStyleVar_Alpha, alpha);
    const ThemeColours& colours = theme::colours();
    ImGui::PushStyleColor(ImGuiCol_WindowBg, n.isError ? colours.noticeErrorBg : colours.noticeInfoBg);
    ImGui::PushStyleColor(ImGuiCol_Border, n.isError ? colours.noticeErrorBorder : colours.noticeInfoBorder);
    char name[32];
    std::snprintf(name, sizeof name, "##notice%d", n.id);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    if (ImGui::Begin(name, nullptr, flags)) {
      ImGui::PushTextWrapPos(std::max(200.0f, view.width - 4 * pad));
      if (n.isError) {
        ImGui::TextColored(colours.noticeErrorText, "%s", i18n::tr("Error"));
        ImGui::SameLine();
        if (widgets::smallButton(trLabel("Close"), i18n::tr("Close the error"))) {
          closeId = n.id;
        }
        ImGui::SameLine();
        if (widgets::smallButton(trLabel("Copy"), i18n::tr("Copy the error"))) {
          ImGui::SetClipboardText(n.text.c_str());
        }
      }
      widgets::announcement(n.text, n.isError);
      ImGui::PopTextWrapPos();
      y -= ImGui::GetWindowHeight() + pad * 0.5f;
    }
    ImGui::End();
    ImGui::PopStyleColor(2);
    ImGui::PopStyleVar();
  }
  if (closeId) {
    std::erase_if(m_notices, [&](const Notice& n) { return n.id == *closeId; });
  }
}

}  // namespace lightlab

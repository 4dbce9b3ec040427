#include "ui/presentation.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace lightlab::presentation {

float uiScale(const PresentationSettings& p) {
  return p.on ? nearestScale(p.scale) : 1.0f;
}

float nearestScale(float scale) {
  float best = kScales[0];
  for (float s : kScales) {
    if (std::fabs(s - scale) < std::fabs(best - scale)) {
      best = s;
    }
  }
  return best;
}

bool menuItems(PresentationSettings& p) {
  const PresentationSettings before = p;
  if (ImGui::MenuItem("Presentation mode", "F9", p.on)) {
    p.on = !p.on;
  }
  ImGui::BeginDisabled(!p.on);
  for (float s : kScales) {
    char label[32];
    std::snprintf(label, sizeof label, "    UI scale ×%g", static_cast<double>(s));
    if (ImGui::MenuItem(label, nullptr, nearestScale(p.scale) == s)) {
      p.scale = s;
    }
  }
  ImGui::EndDisabled();
  return p != before;
}

}  // namespace lightlab::presentation

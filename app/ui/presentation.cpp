#include "ui/presentation.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace lightlab::presentation {

float uiScale(const PresentationSettings& p) {
  return p.on ? nearestScale(p.scale) : 1.0f;
}

bool highContrast(const PresentationSettings& p) {
  return p.on && p.highContrast;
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

void applyHighContrast(ImGuiStyle& style) {
  const ImVec4 black(0.0f, 0.0f, 0.0f, 1.0f);
  const ImVec4 white(1.0f, 1.0f, 1.0f, 1.0f);
  const ImVec4 yellow(1.0f, 0.85f, 0.0f, 1.0f);
  const ImVec4 dimYellow(0.75f, 0.62f, 0.0f, 1.0f);
  const ImVec4 grey(0.22f, 0.22f, 0.22f, 1.0f);
  const ImVec4 lightGrey(0.35f, 0.35f, 0.35f, 1.0f);
  ImVec4* c = style.Colors;
  c[ImGuiCol_Text] = white;
  c[ImGuiCol_TextDisabled] = ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
  c[ImGuiCol_WindowBg] = black;
  c[ImGuiCol_ChildBg] = black;
  c[ImGuiCol_PopupBg] = black;
  c[ImGuiCol_MenuBarBg] = black;
  c[ImGuiCol_Border] = white;
  c[ImGuiCol_FrameBg] = grey;
  c[ImGuiCol_FrameBgHovered] = lightGrey;
  c[ImGuiCol_FrameBgActive] = ImVec4(0.45f, 0.45f, 0.45f, 1.0f);
  c[ImGuiCol_TitleBg] = black;
  c[ImGuiCol_TitleBgActive] = grey;
  c[ImGuiCol_CheckMark] = yellow;
  c[ImGuiCol_SliderGrab] = yellow;
  c[ImGuiCol_SliderGrabActive] = white;
  c[ImGuiCol_Button] = grey;
  c[ImGuiCol_ButtonHovered] = dimYellow;
  c[ImGuiCol_ButtonActive] = yellow;
  c[ImGuiCol_Header] = grey;
  c[ImGuiCol_HeaderHovered] = dimYellow;
  c[ImGuiCol_HeaderActive] = yellow;
  c[ImGuiCol_Separator] = white;
  c[ImGuiCol_ScrollbarBg] = black;
  c[ImGuiCol_ScrollbarGrab] = lightGrey;
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.12f, 0.12f, 0.12f, 1.0f);
  c[ImGuiCol_NavHighlight] = yellow;
  style.FrameBorderSize = 1.0f;
  style.WindowBorderSize = 2.0f;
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
  if (ImGui::MenuItem("    High contrast", nullptr, p.highContrast)) {
    p.highContrast = !p.highContrast;
  }
  ImGui::EndDisabled();
  return p != before;
}

}  // namespace lightlab::presentation

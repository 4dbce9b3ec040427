#pragma once

// Dear ImGui without a window or GL, for the tests of panels: a context at
// 1280×720, a font atlas as the GL backend would build it, and the
// accessible mirror recording what the widgets draw.

#include "ui/accessible_controls.hpp"

#include <imgui.h>

namespace lightlab::test {

inline void startHeadlessImGui() {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(1280.0f, 720.0f);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  accessible::setRecording(true);
}

inline void stopHeadlessImGui() {
  accessible::setRecording(false);
  ImGui::DestroyContext();
}

}  // namespace lightlab::test

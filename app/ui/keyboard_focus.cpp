#include "ui/keyboard_focus.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FocusWindow(nullptr), NavInitWindow: the ring on the first control

namespace lightlab::keyboard_focus {

bool inPanels() {
  return ImGui::GetIO().NavActive;
}

void toggle(const char* const* windows, int count) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  if (inPanels()) {
    ImGui::FocusWindow(nullptr);  // as a click in the view does
    return;
  }
  for (int i = 0; i < count; ++i) {
    ImGuiWindow* window = ImGui::FindWindowByName(windows[i]);
    if (window && window->WasActive && !window->Hidden) {
      ImGui::FocusWindow(window);
      ImGui::NavInitWindow(window, true);
      g.NavDisableHighlight = false;  // show the ring now, not after the first arrow press
      return;
    }
  }
}

}  // namespace lightlab::keyboard_focus

#include "ui/keyboard_focus.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FocusWindow(nullptr), NavInitWindow: the ring on the first control

namespace lightlab::keyboard_focus {

namespace {

// The frame in which toView() took the keyboard: NavActive is what that
// frame's NewFrame found, so until the next one begins it still says a
// panel has it. (NavWindow is no test of that: Dear ImGui leaves it unset
// for a moment while the panels do have the keyboard, and the arrows then
// moved the light.)
int viewTookKeyboardInFrame = -1;

}  // namespace

bool inPanels() {
  return ImGui::GetIO().NavActive && ImGui::GetFrameCount() != viewTookKeyboardInFrame;
}

void toView() {
  ImGui::FocusWindow(nullptr);
  viewTookKeyboardInFrame = ImGui::GetFrameCount();
}

namespace {

// Dear ImGui 1.86 names the main menu bar's window so (BeginMainMenuBar).
constexpr const char* kMenuBarWindow = "##MainMenuBar";

bool shown(const ImGuiWindow* window) {
  return window && window->WasActive && !window->Hidden;
}

void focus(ImGuiWindow* window, ImGuiNavLayer layer) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGui::FocusWindow(window);
  g.NavLayer = layer;
  ImGui::NavInitWindow(window, true);
  g.NavDisableHighlight = false;  // show the ring now, not after the first arrow press
}

}  // namespace

void toggle(const char* const* windows, int count) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGuiWindow* menuBar = ImGui::FindWindowByName(kMenuBarWindow);
  ImGuiWindow* column = nullptr;
  for (int i = 0; i < count && !column; ++i) {
    ImGuiWindow* window = ImGui::FindWindowByName(windows[i]);
    column = shown(window) ? window : nullptr;
  }
  // The view, then the column, then the menu bar, then the view again.
  const bool inMenuBar = g.NavWindow && g.NavWindow->RootWindow == menuBar;
  const bool inColumn = g.NavWindow && column && g.NavWindow->RootWindow == column;
  if (!inPanels() || (!inColumn && !inMenuBar)) {
    if (column) {
      focus(column, ImGuiNavLayer_Main);
      return;
    }
  }
  if (!inMenuBar && shown(menuBar)) {
    focus(menuBar, ImGuiNavLayer_Menu);
    return;
  }
  ImGui::FocusWindow(nullptr);  // as a click in the view does
}

}  // namespace lightlab::keyboard_focus

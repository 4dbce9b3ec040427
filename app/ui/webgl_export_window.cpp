#include "ui/webgl_export_window.hpp"

#include "ui/translated_label.hpp"
#include "ui/ui_state.hpp"
#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

#include <imgui.h>

#include <algorithm>

namespace lightlab {

using i18n::tr;

const std::string* WebglExportUi::chosenStarter() const {
  if (!starter || exerciseInputs.empty()) {
    return nullptr;
  }
  return &exerciseInputs[static_cast<std::size_t>(
      std::clamp(exercise, 0, static_cast<int>(exerciseInputs.size()) - 1))];
}

void webglExportWindow(WebglExportUi& ui, UiActions& actions) {
  if (!ui.open) {
    ui.framesOpen = 0;
    return;
  }
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  // Centred on its first frames: an auto-resized window learns its size
  // only once it has been laid out, so the first frame's pivot is off.
  ImGui::SetNextWindowPos(screen->GetWorkCenter(), ui.framesOpen < 3 ? ImGuiCond_Always : ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ++ui.framesOpen;
  if (!ImGui::Begin(trLabel("Export as WebGL page"), &ui.open,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  widgets::keepWindowOnScreen();
  widgets::windowHeading(tr("Export as WebGL page"), &ui.open);
  // A reading width, so the lines wrap the same in every language and size.
  const float width = ImGui::GetFontSize() * 26.0f;
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  widgets::text(tr("One .html file that draws this scene with plain WebGL: its shaders and numbers written out, "
                   "no library, nothing fetched."),
                true);
  ImGui::PopTextWrapPos();
  ImGui::Spacing();
  widgets::checkbox(trLabel("Assignment starter"), &ui.starter);
  // Said under the box, not in a tooltip: the keyboard's focus on the box
  // would open a tooltip over the list of exercises below it.
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  widgets::textDisabled(
      tr("The page leaves an exercise's function for the student, as a stub with a TODO, and "
         "checks what they write against reference pictures kept in the page."));
  ImGui::PopTextWrapPos();
  if (ui.starter) {
    const char* label = trLabel("Exercise");
    ImGui::SetNextItemWidth(width - ImGui::CalcTextSize(label, nullptr, true).x - ImGui::GetStyle().ItemInnerSpacing.x);
    widgets::combo(label, &ui.exercise, ui.exerciseTitles);
  }
  ImGui::Spacing();
  // Export… is the default button: the keyboard starts on it, and Enter
  // anywhere in the window (a combo's list closed) presses it, so File ▸
  // Export, Enter goes on to choosing the file.
  const bool enter = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && !ImGui::IsAnyItemActive() &&
                     (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
                      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false));
  if (widgets::button(trLabel("Export...")) || enter) {
    ui.open = false;
    actions.exportWebglPage = true;
  }
  ImGui::SetItemDefaultFocus();
  ImGui::SameLine();
  const bool escape = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && !ImGui::IsAnyItemActive() &&
                      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (widgets::button(trLabel("Cancel")) || escape) {
    ui.open = false;
  }
  ImGui::End();
}

}  // namespace lightlab

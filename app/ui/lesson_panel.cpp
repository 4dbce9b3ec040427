#include "ui/lesson_panel.hpp"

#include "lightlab/translation.hpp"
#include "ui/commands.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/text_translations.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <optional>
#include <string>

namespace lightlab {

using i18n::tr;

namespace {

constexpr ImGuiWindowFlags kFixedStrip = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar;

std::string stepsMenuLabel(const LessonUi& lesson) {
  return std::to_string(lesson.current + 1) + " / " + std::to_string(lesson.stepTitles.size());
}

// A menu item for a lesson command, its keys from the command table.
void commandItem(UiActions& actions, Command c, bool enabled = true) {
  const CommandInfo& info = commandInfo(c);
  const std::string keys = shortcutText(info);
  if (widgets::menuItem(trLabel(info.menuLabel), keys.empty() ? nullptr : keys.c_str(), std::nullopt, enabled)) {
    actions.ask(c);
  }
}

void stepsPopup(UiState& ui, UiActions& actions) {
  LessonUi& lesson = ui.lesson;
  if (!widgets::beginPopupMenu("lesson-steps", tr("Steps"))) {
    return;
  }
  const std::string lessonTitle = shownText(lesson.title);  // the lesson's texts in the current language
  ImGui::TextDisabled("%s", lesson.title.empty() ? tr("Lesson") : lessonTitle.c_str());
  for (std::size_t i = 0; i < lesson.stepTitles.size(); ++i) {
    const std::string label =
        std::to_string(i + 1) + "  " + shownText(lesson.stepTitles[i]) + "##step" + std::to_string(i);
    if (widgets::menuItem(label.c_str(), nullptr, i == lesson.current)) {
      actions.goToStep = i;
    }
  }
  ImGui::Separator();
  commandItem(actions, Command::AddStep);
  widgets::tooltip(tr("A new step after this one: the scene and the Teach tools as they are now"));
  commandItem(actions, Command::UpdateStep, lesson.stepChanged);
  widgets::tooltip(tr("This step becomes what is on screen now (its title and notes stay)"));
  commandItem(actions, Command::MoveStepUp, lesson.current > 0);
  commandItem(actions, Command::MoveStepDown, lesson.current + 1 < lesson.stepTitles.size());
  commandItem(actions, Command::DeleteStep, lesson.stepTitles.size() > 1);
  if (widgets::menuItem(trLabel("Edit title and notes"), nullptr, lesson.editing)) {
    lesson.editing = !lesson.editing;
    lesson.showNotes = lesson.showNotes || lesson.editing;
  }
  ImGui::Separator();
  commandItem(actions, Command::SaveLesson);
  commandItem(actions, Command::CloseLesson);
  widgets::endPopupMenu();
}

}  // namespace

float lessonBar(UiState& ui, UiActions& actions, const ViewRect& area) {
  LessonUi& lesson = ui.lesson;
  if (!lesson.open) {
    return 0.0f;
  }
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.width, 0.0f));  // 0: fit the height to the content
  float height = 0.0f;
  if (ImGui::Begin("##lesson-bar", nullptr, kFixedStrip | ImGuiWindowFlags_NoFocusOnAppearing)) {
    if (widgets::arrowButton("##previous", ImGuiDir_Left, tr("Previous step"))) {
      actions.ask(Command::PreviousStep);
    }
    widgets::tooltip(tr("Previous step (Page Up, ←, Backspace)"));
    ImGui::SameLine();
    const std::string number = stepsMenuLabel(lesson);
    if (widgets::button((number + "##steps").c_str())) {
      ImGui::OpenPopup("lesson-steps");
    }
    widgets::tooltip(tr("The steps: jump to one, add, update, move, delete; save the lesson"));
    stepsPopup(ui, actions);
    ImGui::SameLine();
    if (widgets::arrowButton("##next", ImGuiDir_Right, tr("Next step"))) {
      actions.ask(Command::NextStep);
    }
    widgets::tooltip(tr("Next step (Page Down, →, Space)"));
    ImGui::SameLine();

    // The right end: the Notes switch, and a way back when the step was changed.
    const ImGuiStyle& style = ImGui::GetStyle();
    const char* notesLabel = lesson.showNotes ? trLabel("Hide notes") : trLabel("Notes");
    const char* revertLabel = trLabel("As written");
    float rightWidth = widgets::buttonWidth(notesLabel);
    if (lesson.stepChanged) {
      rightWidth += widgets::buttonWidth(revertLabel) + style.ItemSpacing.x;
    }
    const float titleEnd = ImGui::GetWindowContentRegionMax().x - rightWidth - style.ItemSpacing.x;

    // The title, as large as the strip allows: this is the slide's heading.
    // One too long for the room (a translation, presentation's x2) wraps
    // there: the strip grows a line rather than cutting the title off.
    ImGui::AlignTextToFramePadding();
    const float titleStart = ImGui::GetCursorPosX();
    ImGui::PushTextWrapPos(std::max(titleStart + ImGui::GetFontSize() * 4.0f, titleEnd));
    const std::string stepTitle = shownText(lesson.stepTitle);
    widgets::text(stepTitle);
    ImGui::PopTextWrapPos();
    ImGui::SameLine(std::max(titleStart, titleEnd + style.ItemSpacing.x));
    if (lesson.stepChanged) {
      if (widgets::button(revertLabel)) {
        actions.goToStep = lesson.current;
      }
      widgets::tooltip(tr("Back to this step as the lesson has it (what you changed is undone)"));
      ImGui::SameLine();
    }
    if (widgets::button(notesLabel)) {
      actions.ask(Command::ToggleNotes);
    }
    widgets::tooltip(tr("The lecturer's notes for this step (N)"));
    height = ImGui::GetWindowSize().y;
  }
  ImGui::End();
  return height;
}

float lessonNotes(UiState& ui, UiActions& actions, const ViewRect& area) {
  LessonUi& lesson = ui.lesson;
  if (!lesson.open || !lesson.showNotes || (lesson.notes.empty() && !lesson.editing)) {
    return 0.0f;
  }
  const float maxHeight = std::max(ImGui::GetFrameHeightWithSpacing() * 2.0f, area.height / 3.0f);
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y + area.height), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(area.width, 0.0f), ImVec2(area.width, maxHeight));
  float height = 0.0f;
  const ImGuiWindowFlags flags = (kFixedStrip & ~ImGuiWindowFlags_NoScrollbar) | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("##lesson-notes", nullptr, flags)) {
    if (lesson.editing) {
      ImGui::SetNextItemWidth(-1.0f);
      actions.lessonTextEdited |=
          widgets::inputText("##step-title", tr("Step title"), &lesson.stepTitle, tr("Step title"));
      actions.lessonTextEdited |= widgets::inputTextMultiline("##step-notes", &lesson.notes, -1.0f,
                                                              ImGui::GetTextLineHeight() * 5.0f, tr("Step notes"));
      if (widgets::button(trLabel("Done"))) {
        lesson.editing = false;
      }
    } else {
      widgets::text(shownText(lesson.notes), true);  // edited in English, shown in the current language
    }
    height = ImGui::GetWindowSize().y;
  }
  ImGui::End();
  return height;
}

}  // namespace lightlab

#include "ui/exercise_panel.hpp"
#include "ui/translated_label.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"
#include "ui/legible_slider.hpp"
#include "ui/theme_colours.hpp"

#include "ui/widgets.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <string>
#include <vector>

namespace lightlab {

using i18n::tr;

namespace {

// The theme's (ui/theme_colours.hpp): readable on its panels.
const ImVec4& errorColour() {
  return theme::colours().errorText;
}
const ImVec4& passColour() {
  return theme::colours().successText;
}
const ImVec4& busyColour() {
  return theme::colours().warningText;
}

// A monospaced font, when the ImGui layer loaded one (the second font in
// the atlas); the editor works in the default font too.
ImFont* monospaceFont() {
  ImFontAtlas* fonts = ImGui::GetIO().Fonts;
  return fonts->Fonts.Size > 1 ? fonts->Fonts[1] : nullptr;
}

struct CursorWatch {
  int line = 1;  // the cursor's line while the editor is active
};

int watchCursor(ImGuiInputTextCallbackData* data) {
  if (data->EventFlag == ImGuiInputTextFlags_CallbackAlways) {
    auto* watch = static_cast<CursorWatch*>(data->UserData);
    watch->line = 1 + static_cast<int>(std::count(data->Buf, data->Buf + data->CursorPos, '\n'));
  }
  return 0;
}

const ExerciseLineError* errorAt(const ExerciseUi& ui, int line) {
  const auto it =
      std::find_if(ui.errors.begin(), ui.errors.end(), [line](const ExerciseLineError& e) { return e.line == line; });
  return it == ui.errors.end() ? nullptr : &*it;
}

bool ctrlEnterPressed() {
  const ImGuiIO& io = ImGui::GetIO();
  return io.KeyCtrl && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
                        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false));
}

// The student's function: line numbers in a gutter beside the text, lines
// with errors marked in both. The text field is as tall as its text, inside
// a child that scrolls, so the gutter and the text scroll together; the
// child follows the cursor.
void editor(ExerciseUi& ui, ExerciseActions& actions, float height) {
  ImFont* mono = monospaceFont();
  if (mono) {
    ImGui::PushFont(mono);
  }
  const ImGuiStyle& style = ImGui::GetStyle();
  const float lineHeight = ImGui::GetTextLineHeight();
  const int lines = exerciseLineCount(ui.text);
  const float gutter = ImGui::CalcTextSize("000").x + style.ItemSpacing.x * 2.0f;

  ImGui::PushStyleColor(ImGuiCol_ChildBg, style.Colors[ImGuiCol_FrameBg]);
  ImGui::BeginChild("##code-scroll", ImVec2(-FLT_MIN, height), true, ImGuiWindowFlags_NoMove);
  ImGui::PopStyleColor();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float textTop = origin.y + style.FramePadding.y;
  const float fieldHeight = std::max(ImGui::GetContentRegionAvail().y,
                                     (static_cast<float>(lines) + 1.0f) * lineHeight + 2.0f * style.FramePadding.y);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float right = origin.x + ImGui::GetContentRegionAvail().x;
  const float visibleTop = ImGui::GetWindowPos().y;
  const float visibleBottom = visibleTop + ImGui::GetWindowHeight();
  for (int line = 1; line <= lines; ++line) {
    const float y = textTop + static_cast<float>(line - 1) * lineHeight;
    if (y + lineHeight < visibleTop || y > visibleBottom) {
      continue;
    }
    const std::string number = std::to_string(line);
    const float w = ImGui::CalcTextSize(number.c_str()).x;
    const ExerciseLineError* error = errorAt(ui, line);
    if (error) {
      draw->AddRectFilled(ImVec2(origin.x, y), ImVec2(right, y + lineHeight), theme::u32(theme::colours().errorLineBg));
    }
    draw->AddText(ImVec2(origin.x + gutter - style.ItemSpacing.x - w, y),
                  error ? theme::u32(theme::colours().errorLineNumber) : ImGui::GetColorU32(ImGuiCol_TextDisabled),
                  number.c_str());
    if (error && ImGui::IsMouseHoveringRect(ImVec2(origin.x, y), ImVec2(origin.x + gutter, y + lineHeight))) {
      ImGui::SetTooltip("%s", error->message.c_str());
    }
  }

  ImGui::SetCursorScreenPos(ImVec2(origin.x + gutter, origin.y));
  if (ui.focusEditor) {
    ImGui::SetKeyboardFocusHere();
    ui.focusEditor = false;
  }
  CursorWatch cursor;
  ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(0, 0, 0, 0));  // the child's background and the marks show
  const ImGuiInputTextFlags flags = ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackAlways;
  actions.edited |= widgets::inputTextMultiline("##code", &ui.text, -FLT_MIN, fieldHeight, tr("Your function"), flags,
                                                watchCursor, &cursor);
  ImGui::PopStyleColor();
  const ImVec2 shownMin = ImGui::GetWindowPos();
  ui.editorX = shownMin.x + ImGui::GetWindowWidth() * 0.5f;
  ui.editorY = shownMin.y + std::min(ImGui::GetWindowHeight() * 0.5f, lineHeight * 1.5f);
  if (ImGui::IsItemDeactivated() && ctrlEnterPressed()) {
    // ImGui 1.86 ends the editing on Ctrl+Enter: check (with Shift: grade), and type on.
    (ImGui::GetIO().KeyShift ? actions.grade : actions.checkNow) = true;
    ui.focusEditor = true;
  }
  if (ImGui::IsItemActive()) {
    const float y = static_cast<float>(cursor.line - 1) * lineHeight + style.FramePadding.y;
    const float shown = ImGui::GetWindowHeight() - 2.0f * style.WindowPadding.y;
    if (y < ImGui::GetScrollY()) {
      ImGui::SetScrollY(y);
    } else if (y + lineHeight > ImGui::GetScrollY() + shown) {
      ImGui::SetScrollY(y + lineHeight - shown);
    }
  }
  ImGui::EndChild();
  if (mono) {
    ImGui::PopFont();
  }
}

void liveStatus(const ExerciseUi& ui) {
  ImGui::PushTextWrapPos(0.0f);
  if (!ui.liveAvailable) {
    widgets::textDisabled(tr("Nothing can check your code here: the live view and Grade are off."));
    ImGui::PopTextWrapPos();
    return;
  }
  const char* kept =
      ui.anyDrawn ? tr("your last good version stays on screen") : tr("the view shows the reference only");
  const long errors = static_cast<long>(ui.errors.size());
  switch (ui.live) {
    case ExerciseLiveStatus::Waiting:
      widgets::textDisabled(tr("Edited: checked when you pause typing (Ctrl+Enter checks now)"));
      break;
    case ExerciseLiveStatus::Checking: widgets::textColored(busyColour(), tr("Checking\u2026")); break;
    case ExerciseLiveStatus::Drawn: widgets::textColored(passColour(), tr("Compiles; drawn live on the left")); break;
    case ExerciseLiveStatus::Refused:
      // TRANSLATORS: %s is "your last good version stays on screen" or "the view shows the reference only".
      widgets::textColored(errorColour(), formatted(i18n::trn("Refused before compiling (%ld problem); %s",
                                                              "Refused before compiling (%ld problems); %s", errors),
                                                    errors, kept));
      break;
    case ExerciseLiveStatus::CompileError:
      widgets::textColored(errorColour(), formatted(i18n::trn("Does not compile (%ld error); %s",
                                                              "Does not compile (%ld errors); %s", errors),
                                                    errors, kept));
      break;
    case ExerciseLiveStatus::TimedOut: widgets::textColored(errorColour(), ui.liveMessage + "; " + kept); break;
    case ExerciseLiveStatus::Failed:
      widgets::textColored(errorColour(), formatted(tr("Not checked: %s"), ui.liveMessage.c_str()));
      break;
  }
  if (ui.live == ExerciseLiveStatus::CompileError || ui.live == ExerciseLiveStatus::Refused) {
    constexpr std::size_t kShown = 4;
    for (std::size_t i = 0; i < std::min(ui.errors.size(), kShown); ++i) {
      const ExerciseLineError& e = ui.errors[i];
      if (e.line > 0) {
        widgets::textColored(errorColour(), formatted(tr("line %d: %s"), e.line, e.message.c_str()));
      } else {
        widgets::textColored(errorColour(), e.message);
      }
    }
    if (ui.errors.size() > kShown) {
      const long more = static_cast<long>(ui.errors.size() - kShown);
      char text[96];
      std::snprintf(text, sizeof text, i18n::trn("and %ld more", "and %ld more", more), more);
      widgets::textDisabled(text);
    }
  }
  ImGui::PopTextWrapPos();
}

void resetQuestion(const ExerciseUi& ui, ExerciseActions& actions) {
  ImGui::SetNextWindowSizeConstraints(ImVec2(ImGui::GetFontSize() * 16.0f, 0.0f),
                                      ImVec2(ImGui::GetFontSize() * 26.0f, FLT_MAX));
  if (!ImGui::BeginPopupModal(trLabel("Reset to stub?"), nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return;
  }
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
  const std::string title = shownText(ui.title);  // as the panel shows it
  widgets::text(
      formatted(tr("Replace your function in \"%s\" with the exercise's stub? Your text is kept beside your work as a "
                   ".before-reset.glsl file in the settings folder."),
                title.c_str()));
  ImGui::PopTextWrapPos();
  if (widgets::button(trLabel("Reset to stub"))) {
    actions.resetToStub = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (widgets::button(trLabel("Keep my function")) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void viewChoice(ExerciseUi& ui) {
  struct Choice {
    ExerciseView view;
    const char* label;
    const char* help;
  };
  constexpr Choice kChoices[] = {
      {ExerciseView::Split, i18n::trNoop("Side by side"),
       i18n::trNoop("Yours on the left, the reference on the right (drag the divider's place below)")},
      {ExerciseView::Difference, i18n::trNoop("Difference"),
       i18n::trNoop("Where yours differs from the reference: black is equal, bright is far off")},
      {ExerciseView::Yours, i18n::trNoop("Yours"), i18n::trNoop("Only your function's picture")},
      {ExerciseView::Reference, i18n::trNoop("Reference"), i18n::trNoop("Only the reference's picture")},
  };
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(tr("View:"));
  const float row = ImGui::GetContentRegionAvail().x;
  // TRANSLATORS: the group of the exercise's view choices (side by side, difference, ...), for a screen reader.
  const char* group = i18n::trc("exercise view", "View");
  for (const Choice& c : kChoices) {
    widgets::sameLineIfFits(trLabel(c.label), row);
    if (widgets::radio(group, trLabel(c.label), ui.view == c.view)) {
      ui.view = c.view;
    }
    widgets::tooltip(i18n::tr(c.help));
  }
}

// Which test case's scene the view shows.
void caseChoice(const ExerciseUi& ui, ExerciseActions& actions) {
  if (ui.caseNames.empty()) {
    return;
  }
  const auto label = [&ui](std::size_t i) { return std::to_string(i + 1) + ". " + shownText(ui.caseNames[i]); };
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(tr("Scene:"));
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const std::size_t shown = std::min(ui.shownCase, ui.caseNames.size() - 1);
  std::vector<std::string> labels;
  labels.reserve(ui.caseNames.size());
  for (std::size_t i = 0; i < ui.caseNames.size(); ++i) {
    labels.push_back(label(i));
  }
  int chosen = static_cast<int>(shown);
  if (widgets::combo("##case", &chosen, labels, nullptr, tr("Test case's scene"))) {
    actions.showCase = static_cast<std::size_t>(chosen);
  }
  widgets::tooltip(tr("The test cases' scenes: try your function on each"));
}

void verdict(const ExerciseUi& ui, ExerciseActions& actions) {
  if (ui.grading) {
    widgets::textColored(busyColour(), tr("Grading\u2026"));
    return;
  }
  if (!ui.graded) {
    ImGui::PushTextWrapPos(0.0f);
    widgets::textDisabled(tr("Grade renders every test case with your function and compares it with the reference."));
    ImGui::PopTextWrapPos();
    return;
  }
  ImGui::PushTextWrapPos(0.0f);
  // A status: a screen reader says the verdict when it comes.
  ImGui::PushStyleColor(ImGuiCol_Text, ui.allPass ? passColour() : errorColour());
  widgets::announcement(ui.verdict, false);
  ImGui::PopStyleColor();
  if (!ui.gradedIsCurrent) {
    widgets::textDisabled(tr("(of your function before its last edit: Grade again)"));
  }
  for (std::size_t i = 0; i < ui.cases.size(); ++i) {
    const ExerciseCaseLine& c = ui.cases[i];
    ImGui::PushID(static_cast<int>(i));
    // TRANSLATORS: a test case's result in the exercise's verdict.
    ImGui::TextColored(c.passed ? passColour() : errorColour(), "%s", c.passed ? tr("pass") : tr("FAIL"));
    ImGui::SameLine();
    const std::string name = shownText(c.name);
    const std::string spoken =
        std::string(c.passed ? tr("pass") : tr("FAIL")) + ": " + name + (c.detail.empty() ? "" : ". " + c.detail);
    // A selectable draws its label's lines but does not wrap it.
    const std::string shown = widgets::linesBrokenAt(name, ImGui::GetContentRegionAvail().x);
    if (widgets::selectable(shown.c_str(), ui.shownCase == i, spoken.c_str())) {
      actions.showCase = i;
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s%s%s", c.detail.c_str(), c.detail.empty() ? "" : "\n", tr("Click: show this case's scene"));
    }
    ImGui::PopID();
  }
  ImGui::PopTextWrapPos();
}

}  // namespace

int exerciseLineCount(const std::string& text) {
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

int exerciseLineAt(const std::string& text, int cursor) {
  const auto end = text.begin() + std::clamp(cursor, 0, static_cast<int>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

float exercisePanel(ExerciseUi& ui, ExerciseActions& actions, float top, bool presentation) {
  if (!ui.open) {
    return 0.0f;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float height = viewport->Size.y - top;
  const float font = ImGui::GetFontSize();
  // Wide enough for a line of GLSL, and never so wide that the object has
  // no room: in presentation mode (a larger font) at most 45 % of the window.
  const float widest = std::max(font * 16.0f, viewport->Size.x * (presentation ? 0.45f : 0.55f));
  const float narrowest = std::min(font * 22.0f, widest);
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(std::clamp(font * 30.0f, narrowest, widest), height), ImGuiCond_FirstUseEver);
  if (ui.fontSize > 0.0f && ui.fontSize != font) {
    ImGui::SetNextWindowSize(ImVec2(std::clamp(ui.width * font / ui.fontSize, narrowest, widest), height),
                             ImGuiCond_Always);
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(narrowest, height), ImVec2(widest, height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar |
                                 ImGuiWindowFlags_NoFocusOnAppearing;  // the keyboard starts in the view
  float width = 0.0f;
  if (ImGui::Begin("Exercise", nullptr, flags)) {
    const ImGuiStyle& style = ImGui::GetStyle();
    // The title, and Close at the right.
    const char* closeLabel = trLabel("Close exercise");
    const float closeWidth = widgets::buttonWidth(closeLabel);
    ImGui::AlignTextToFramePadding();
    const std::string title = shownText(ui.title);  // the exercise's texts in the current language
    widgets::windowHeading(title.c_str());
    // A title longer than the room beside Close wraps there, never runs under the button.
    const float closeX = ImGui::GetWindowContentRegionMax().x - closeWidth;
    ImGui::PushTextWrapPos(closeX - style.ItemSpacing.x);
    ImGui::TextUnformatted(title.c_str());
    ImGui::PopTextWrapPos();
    ImGui::SameLine(std::max(ImGui::GetCursorPosX(), closeX));
    if (widgets::button(closeLabel)) {
      actions.close = true;
    }
    widgets::tooltip(tr("Back to the scene panels (your function is kept for next time)"));

    // The task in words: as tall as it is, up to a quarter of the panel.
    const float wrap = ImGui::GetContentRegionAvail().x - style.ScrollbarSize;
    const std::string task = shownText(ui.task);
    const float taskHeight =
        std::min(ImGui::CalcTextSize(task.c_str(), nullptr, false, wrap).y + style.WindowPadding.y, height * 0.25f);
    ImGui::BeginChild("##task", ImVec2(-FLT_MIN, taskHeight), false);
    widgets::text(task, true);
    ImGui::EndChild();
    ImGui::Separator();

    // Below the editor: the live status, the buttons, the view, the
    // verdict; measured as drawn last frame, so the editor gets the rest.
    const float below = ui.belowEditor > 0.0f
                            ? ui.belowEditor
                            : ImGui::GetFrameHeightWithSpacing() * 5.0f + ImGui::GetTextLineHeightWithSpacing() * 3.0f;
    editor(ui, actions, std::max(ImGui::GetFrameHeight() * 5.0f, ImGui::GetContentRegionAvail().y - below));
    const float editorEnd = ImGui::GetCursorPosY();

    liveStatus(ui);
    ImGui::BeginDisabled(!ui.liveAvailable || ui.grading);
    if (widgets::button(trLabel("Grade"))) {
      actions.grade = true;
    }
    ui.gradeX = (ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) * 0.5f;
    ui.gradeY = (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f;
    ImGui::EndDisabled();
    widgets::tooltip(
        tr("Render every hidden test case with your function and compare it with the reference (Ctrl+Shift+Enter in "
           "the editor)"));
    ImGui::BeginDisabled(ui.grading);
    widgets::sameLineIfFits(trLabel("Reset to stub\u2026"),
                            ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x);
    if (widgets::button(trLabel("Reset to stub\u2026"))) {
      ImGui::OpenPopup(trLabel("Reset to stub?"));
    }
    ImGui::EndDisabled();
    resetQuestion(ui, actions);
    widgets::sameLineIfFits(trLabel("Download my function"),
                            ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x);
    if (widgets::button(trLabel("Download my function"))) {
      actions.download = true;
    }
    widgets::tooltip(
        tr("Save your function as a .glsl file: the file you hand in (open or drop a .glsl to load one back)"));
    viewChoice(ui);
    caseChoice(ui, actions);
    if (ui.view == ExerciseView::Split) {
      ImGui::SetNextItemWidth(-FLT_MIN);
      widgets::legibleSliderFloat("##divider", &ui.divider, 0.05f, 0.95f, tr("divider %.2f"));
      widgets::tooltip(tr("Where yours ends and the reference begins"));
    }
    ImGui::Separator();
    verdict(ui, actions);
    ui.belowEditor = ImGui::GetCursorPosY() - editorEnd + style.WindowPadding.y;
    width = ImGui::GetWindowSize().x;
  }
  ui.width = width;
  ui.fontSize = font;
  ImGui::End();
  return width;
}

}  // namespace lightlab

// The window's frame around the panels: menu bar, sidebar, screenshot
// panel, help and about.
#include "ui/language_menu.hpp"
#include "ui/model_file_panel.hpp"
#include "ui/panels.hpp"
#include "ui/presentation.hpp"
#include "ui/teach_panels.hpp"
#include "ui/theme.hpp"
#include "ui/translated_label.hpp"
#include "ui/ui_ranges.hpp"
#include "ui/widgets.hpp"

#include "lightlab/builtin_challenges.hpp"
#include "lightlab/builtin_exercises.hpp"
#include "lightlab/builtin_lessons.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

using i18n::tr;

namespace {

// What the mouse and the window do; the keys come from the command table.
struct PointerHelp {
  const char* what;
  const char* does;
};

constexpr PointerHelp kPointerHelp[] = {
    {i18n::trNoop("Left drag"), i18n::trNoop("Orbit the camera about its target")},
    {i18n::trNoop("Shift+left / middle drag"), i18n::trNoop("Pan")},
    {i18n::trNoop("Wheel"), i18n::trNoop("Zoom")},
    {i18n::trNoop("Drag a light's marker"), i18n::trNoop("Move the light (directional: turn it)")},
    {i18n::trNoop("Drop a file"), i18n::trNoop("Open a .json scene, a LightLab PNG or a .gltf / .glb model")},
    {i18n::trNoop("Ctrl+click a slider"), i18n::trNoop("Reset it to its default (undo with Ctrl+Z)")},
    {i18n::trNoop("Keyboard focus + Enter on a slider"), i18n::trNoop("Type a value (α also has its own field)")},
};

// A menu item for a command, with its keys from the table.
// `checked`: the command is a switch in that state (View ▸ Panels).
void commandItem(UiActions& actions, Command c, std::optional<bool> checked = std::nullopt, bool enabled = true,
                 const char* label = nullptr) {
  const CommandInfo& info = commandInfo(c);
  const std::string keys = shortcutText(info);
  if (widgets::menuItem(label ? label : trLabel(info.menuLabel), keys.empty() ? nullptr : keys.c_str(), checked,
                        enabled)) {
    actions.ask(c);
  }
}

}  // namespace

float mainMenuBar(UiState& ui, UiActions& actions, bool fullScreen) {
  float height = 0.0f;
  if (!ImGui::BeginMainMenuBar()) {
    return height;
  }
  if (widgets::beginMenu(trLabel("File"))) {
    commandItem(actions, Command::OpenScene);
    commandItem(actions, Command::SaveScene, std::nullopt, true,
                ui.platform.browser ? trLabel("Save scene (download)") : nullptr);
    if (ui.lesson.open) {
      commandItem(actions, Command::SaveLesson, std::nullopt, true,
                  ui.platform.browser ? trLabel("Save lesson (download)") : nullptr);
    }
    if (ui.platform.sceneLinks) {
      commandItem(actions, Command::CopyLink);
      widgets::tooltip(tr(commandInfo(Command::CopyLink).help));
    }
    ImGui::Separator();
    commandItem(actions, Command::Screenshot);
    if (ui.platform.animationExport) {
      commandItem(actions, Command::ExportAnimation);
    }
    commandItem(actions, Command::ExportWebglPage, std::nullopt, true,
                ui.platform.browser ? trLabel("Export as WebGL page (download)") : nullptr);
    widgets::tooltip(tr(commandInfo(Command::ExportWebglPage).help));
    if (!ui.platform.browser) {
      commandItem(actions, Command::ReloadShaders);
    }
    if (ui.platform.quit) {
      ImGui::Separator();
      commandItem(actions, Command::Quit);
    }
    widgets::endMenu();
  }
  if (widgets::beginMenu(trLabel("Edit"))) {
    commandItem(actions, Command::Undo, std::nullopt, ui.canUndo);
    commandItem(actions, Command::Redo, std::nullopt, ui.canRedo);
    widgets::endMenu();
  }
  if (widgets::beginMenu(trLabel("Scenes"))) {
    for (const BuiltinScene& b : builtinScenes()) {
      const std::string title(trLabel(b.title.data()));  // the built-ins' names: literals, marked trNoop
      const bool variant = b.id.ends_with("-specular");
      if (variant) {
        ImGui::Indent();
      }
      if (widgets::menuItem(title.c_str())) {
        actions.builtinScene = std::string(b.id);
      }
      const std::string description(tr(b.description.data()));
      widgets::tooltip(description.c_str());
      if (variant) {
        ImGui::Unindent();
      }
    }
    ImGui::Separator();
    ImGui::TextDisabled("%s", tr("Lessons"));
    for (const BuiltinLesson& b : builtinLessons()) {
      const std::string title(trLabel(b.title.data()));
      if (widgets::menuItem(title.c_str())) {
        actions.builtinScene = std::string(b.id);
      }
      widgets::tooltip(
          tr("Step through it with Page Down / Page Up (a presenter clicker), \u2192 / \u2190 or Space / "
             "Backspace"));
    }
    ImGui::Separator();
    ImGui::TextDisabled("%s", tr("Challenges"));
    for (const BuiltinChallenge& b : builtinChallenges()) {
      const std::string title(trLabel(b.title.data()));
      if (widgets::menuItem(title.c_str())) {
        actions.builtinScene = std::string(b.id);
      }
      widgets::tooltip(tr("Match the target: move the challenge's parameters until your view is the target"));
    }
    ImGui::Separator();
    ImGui::TextDisabled("%s", tr("Exercises"));
    for (const BuiltinExercise& b : builtinExercises()) {
      if (widgets::menuItem(trLabel(b.exercise.title.c_str()))) {  // its JSON's title: in the catalog
        actions.builtinScene = std::string(b.id);
      }
      widgets::tooltip(tr("Write one function of the shader yourself; Grade compares it with the reference"));
    }
    widgets::endMenu();
  }
  if (widgets::beginMenu(trLabel("View"))) {
    commandItem(actions, Command::TogglePanels, ui.panelsVisible);
    commandItem(actions, Command::FullScreen, fullScreen);
    ImGui::Separator();
    actions.presentationChanged |= presentation::menuItems(ui.presentation);
    actions.themeChanged |= theme::menu(ui.theme);
    actions.languageChanged |= languageMenu(&ui.language, ui.platform.browser);
    ImGui::Separator();
    commandItem(actions, Command::FrameCamera);
    commandItem(actions, Command::ResetCamera);
    widgets::endMenu();
  }
  teachMenu(ui.teach);
  if (widgets::beginMenu(trLabel("Help"))) {
    commandItem(actions, Command::Help, ui.helpOpen);
    if (widgets::menuItem(trLabel("About LightLab"))) {
      ui.aboutOpen = true;
    }
    widgets::endMenu();
  }
  if (!ui.sceneName.empty()) {
    const float w = ImGui::CalcTextSize(ui.sceneName.c_str()).x;
    ImGui::SameLine(std::max(ImGui::GetCursorPosX(), ImGui::GetWindowWidth() - w - ImGui::GetFontSize()));
    ImGui::TextDisabled("%s", ui.sceneName.c_str());
  }
  height = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
  return height;
}

void screenshotPanel(UiState& ui, UiActions& actions, int viewWidth, int viewHeight) {
  ScreenshotSettings& s = ui.screenshot;
  if (ui.platform.screenshotFolder) {
    ImGui::TextUnformatted(tr("Folder"));
    const char* defaultLabel = trLabel("Default");
    const float defaultWidth = widgets::buttonWidth(defaultLabel);
    ImGui::SetNextItemWidth(-(defaultWidth + ImGui::GetStyle().ItemSpacing.x));
    widgets::inputText("##folder", "~/Pictures/LightLab", &s.folder, tr("Screenshot folder"));
    widgets::tooltip(tr("Screenshots are saved here as lightlab-DATE-TIME.png, never over an existing file"));
    ImGui::SameLine();
    if (widgets::button(defaultLabel, 0.0f, 0.0f, tr("Default screenshot folder"))) {
      s.folder.clear();
    }
    widgets::tooltip(tr("~/Pictures/LightLab (or the current folder)"));
  } else {
    widgets::text(tr("Screenshots are downloads, named lightlab-DATE-TIME.png, each carrying its scene."), true);
  }

  char viewSize[96];
  std::snprintf(viewSize, sizeof viewSize, tr("View size (%d × %d)"), viewWidth, viewHeight);
  char viewLabel[128];
  // ###: one control whatever the size it names.
  std::snprintf(viewLabel, sizeof viewLabel, "%s###view-size", viewSize);
  const char* sizeGroup = tr("Screenshot size");
  if (widgets::radio(sizeGroup, viewLabel, !s.customSize)) {
    s.customSize = false;
  }
  if (widgets::radio(sizeGroup, trLabel("Chosen size, rendered offscreen"), s.customSize)) {
    s.customSize = true;
  }
  if (s.customSize) {
    ImGui::Indent();
    int size[2] = {s.width, s.height};
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
    if (widgets::intFields2(trLabel("Pixels"), size, tr("Width in pixels"), tr("Height in pixels"))) {
      s.width = std::clamp(size[0], 1, ui_ranges::kMaxScreenshotWidth);
      s.height = std::clamp(size[1], 1, ui_ranges::kMaxScreenshotHeight);
    }
    struct Preset {
      const char* name;
      int w, h;
    };
    constexpr Preset presets[] = {{"1080p", 1920, 1080}, {"4K", 3840, 2160}, {"8K", 7680, 4320}};
    for (const Preset& p : presets) {
      if (&p != presets) {
        ImGui::SameLine();
      }
      if (widgets::smallButton(p.name)) {
        s.width = p.w;
        s.height = p.h;
      }
    }
    ImGui::Unindent();
  }
  ImGui::BeginDisabled(s.customSize);
  bool withPanels = s.withPanels && !s.customSize;
  if (widgets::checkbox(trLabel("Include the panels"), &withPanels)) {
    s.withPanels = withPanels;
  }
  ImGui::EndDisabled();
  widgets::tooltip(tr("The whole window as it looks (at the view's size only)"));
  if (widgets::button(trLabel("Take screenshot  (F12)"), -1.0f, 0.0f)) {
    actions.ask(Command::Screenshot);
  }
  if (!ui.lastScreenshot.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    widgets::textDisabled(formatted(tr("Last: %s"), ui.lastScreenshot.c_str()));
    ImGui::PopTextWrapPos();
    if (widgets::smallButton(trLabel("Copy path"), tr("Copy the screenshot's path"))) {
      ImGui::SetClipboardText(ui.lastScreenshot.c_str());
    }
  }
}

float sidebar(Scene& scene, UiState& ui, UiActions& actions, float top, int viewWidth, int viewHeight, bool* changed) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float height = viewport->Size.y - top;
  const float font = ImGui::GetFontSize();
  // Presentation mode is for the room: what the back row must see is the
  // object, and the lecturer reaches for a slider now and then. So there the
  // sidebar takes at most 30 % of the window, or the 18 fonts its rows are
  // laid out for if that is more (it scrolls, and Tab still hides it): the
  // scaled default width alone would take 47 % of a 1280×720 window at ×1.5
  // and leave the object and the Teach windows no room, and anything
  // narrower than 18 fonts cuts rows off (at ×2, 200 % text, WCAG 1.4.4, 30 %
  // is 12 fonts: the colour fields vanished). Outside it, up to 60 % if the
  // user drags it that wide.
  const float widest = ui.presentation.on ? std::max(font * 18.0f, viewport->Size.x * 0.3f)
                                          : std::max(font * 18.0f, viewport->Size.x * 0.6f);
  const float narrowest = std::min(font * 18.0f, widest);
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(std::min(font * 25.0f, widest), height), ImGuiCond_FirstUseEver);
  if (ui.sidebarFontSize > 0.0f && ui.sidebarFontSize != font) {
    ImGui::SetNextWindowSize(
        ImVec2(std::min(widest, std::max(ui.sidebarWidth * font / ui.sidebarFontSize, font * 22.0f)), height),
        ImGuiCond_Always);
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(narrowest, height), ImVec2(widest, height));
  float width = 0.0f;
  // NoFocusOnAppearing: at the start the keyboard is the view's (its arrow
  // keys move the light); a click or F6 gives it to the panels.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("Controls", nullptr, flags)) {
    ImGui::PushItemWidth(-font * 7.5f);
    ImGui::PushTextWrapPos(0.0f);  // at the sidebar's edge: a long line wraps, never runs off it
    if (!ui.model.path.empty() && widgets::section(trLabel("Model file"), true)) {
      modelFilePanel(ui, actions);
    }
    if (widgets::section(trLabel("Material"), true)) {
      *changed |= materialPanel(scene, ui);
    }
    if (widgets::section(trLabel("Lighting model"), true)) {
      *changed |= modelPanel(scene, ui);
    }
    if (widgets::section(trLabel("Lights"), true)) {
      *changed |= lightsPanel(scene, ui);
    }
    if (widgets::section(trLabel("Object"), false)) {
      *changed |= objectPanel(scene, ui);
    }
    if (widgets::section(trLabel("Camera"), false)) {
      *changed |= cameraPanel(scene, ui, actions);
    }
    if (widgets::section(trLabel("Screenshot"), false)) {
      screenshotPanel(ui, actions, viewWidth, viewHeight);
    }
    ImGui::PopItemWidth();
    ImGui::Spacing();
    // In the page Tab moves the browser's focus into the panels' elements
    // (web/page.js): hiding the panels is View ▸ Panels there.
    ImGui::TextDisabled("%s", ui.platform.browser ? tr("F1: shortcuts · Tab: to the controls")
                                                  : tr("F1: shortcuts · Tab: hide panels"));
    ImGui::PopTextWrapPos();
  }
  width = ImGui::GetWindowWidth();
  ui.sidebarWidth = width;
  ui.sidebarFontSize = font;
  ImGui::End();
  return width;
}

void helpWindow(UiState& ui) {
  if (!ui.helpOpen) {
    return;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  // Centred each time it opens, and no taller than the window: at 1280×720
  // (or presentation ×2) the list is longer than the screen and scrolls
  // inside its window rather than running off the bottom.
  ImGui::SetNextWindowPos(viewport->GetWorkCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f),
                                      ImVec2(viewport->WorkSize.x * 0.96f, viewport->WorkSize.y * 0.94f));
  if (ImGui::Begin(trLabel("Shortcuts"), &ui.helpOpen,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    // Placed at the size it had when last open: at presentation's ×2 after ×1 it grows past the screen's edge.
    widgets::keepWindowOnScreen();
    widgets::windowHeading(tr("Keyboard shortcuts"), &ui.helpOpen);
    std::vector<std::pair<std::string, std::string>> rows;
    for (const CommandInfo& c : commandTable()) {
      std::string keys = shortcutText(c);
      if (ui.platform.browser && keys == "Tab") {
        keys = tr("View > Panels");  // a page's Tab moves between its controls
      }
      if (!keys.empty() && !(ui.platform.browser && c.desktopOnly)) {
        rows.emplace_back(keys,
                          c.lessonOnly ? std::string(tr(c.help)) + tr(" (in a lesson)") : std::string(tr(c.help)));
      }
    }
    for (const PointerHelp& p : kPointerHelp) {
      rows.emplace_back(tr(p.what), tr(p.does));
    }
    // Both columns within the window's widest (96 % of the screen), each
    // wrapping: the keys at their longest up to a third of it, what they do
    // in the rest up to a reading width. (A German line, or any line at
    // presentation's ×2, is longer than the screen.)
    const ImGuiStyle& style = ImGui::GetStyle();
    const float widest = viewport->WorkSize.x * 0.96f - 2.0f * style.WindowPadding.x - style.ScrollbarSize -
                         4.0f * style.CellPadding.x - 2.0f;
    float keysWidth = 0.0f;
    for (const auto& [keys, does] : rows) {
      keysWidth = std::max(keysWidth, ImGui::CalcTextSize(keys.c_str()).x);
    }
    keysWidth = std::min(keysWidth, widest / 3.0f);
    const float doesWidth = std::min(ImGui::GetFontSize() * 46.0f, widest - keysWidth);
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableSetupColumn(tr("Key"), ImGuiTableColumnFlags_WidthFixed, keysWidth);
      ImGui::TableSetupColumn(tr("Does"), ImGuiTableColumnFlags_WidthFixed, doesWidth);
      ImGui::TableHeadersRow();
      for (const auto& [keys, does] : rows) {
        ImGui::TableNextRow();
        // Wrapped at each cell's own right edge (its column's width).
        ImGui::TableSetColumnIndex(0);
        widgets::text(keys, true);
        ImGui::TableSetColumnIndex(1);
        widgets::text(does, true);
      }
      ImGui::EndTable();
    }
    if (ui.platform.browser) {
      // Browsers keep some keys for themselves (F12 opens the developer
      // tools in several; F11 and F1 in some): the menus do the same.
      widgets::text(tr("In a browser: Ctrl+S takes a screenshot where F12 opens the developer tools;"));
      widgets::text(tr("View > Full screen where F11 is the browser's; Help > Shortcuts where F1 is."));
      widgets::text(tr("Tab and Shift+Tab move between the panels' controls; Esc goes back to the view."));
      widgets::text(tr("One finger orbits, two fingers pinch to zoom on a touch screen."));
    }
    ImGui::TextDisabled("%s", tr("Press F1 or Esc to close."));
  }
  ImGui::End();
}

void aboutWindow(UiState& ui) {
  if (!ui.aboutOpen) {
    return;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin(trLabel("About LightLab"), &ui.aboutOpen,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    widgets::windowHeading(tr("About LightLab"), &ui.aboutOpen);
    widgets::text(tr("LightLab: Phong and Blinn-Phong lighting, live."));
    widgets::text("colour = Σ [ ka·La + att·( kd·Ld·max(n·l,0) + ks·Ls·s^α ) ]");
    ImGui::TextDisabled("%s", tr("Pixels are the equation's numbers: no gamma, no tone mapping."));
    ImGui::Text("Dear ImGui %s", ImGui::GetVersion());
  }
  ImGui::End();
}

}  // namespace lightlab

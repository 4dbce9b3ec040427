#include "ui/theme.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

#include <imgui.h>

#include <string>

namespace lightlab::theme {

namespace {

// A colour as 0–255 bytes, as the panels wrote them with IM_COL32: the dark
// theme's are those, unchanged.
ImVec4 bytes(int r, int g, int b, int a = 255) {
  return ImVec4(static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f, static_cast<float>(b) / 255.0f,
                static_cast<float>(a) / 255.0f);
}

// Dear ImGui's dark style with LightLab's panels (grey-blue, blue headers).
// Changed from ImGui's defaults where a ratio fell short: frames get a
// border (their fill is 1.4:1 against the panel, under 1.4.11's 3:1),
// TextDisabled is lighter (ImGui's 0.5 grey is 4.1:1), a hovered or pressed
// button darker (ImGui's bright blue under white text is 3:1), the progress
// bar's fill blue instead of gold (1.9:1 under white text), the slider's
// grab and the check mark lighter and a hovered or pressed field darker
// (ImGui's grab is 2.2:1 on a hovered field, 1.7:1 on a pressed one), the
// scrollbar's grab lighter.
void darkColours(ImVec4* c) {
  c[ImGuiCol_TextDisabled] = ImVec4(0.66f, 0.67f, 0.70f, 1.0f);
  c[ImGuiCol_WindowBg] = ImVec4(0.11f, 0.12f, 0.14f, 0.97f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.14f, 0.15f, 0.18f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.55f, 0.58f, 0.64f, 1.0f);
  c[ImGuiCol_Separator] = ImVec4(0.43f, 0.43f, 0.50f, 0.50f);  // ImGui's border colour: a separator is no control
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.18f, 0.27f, 0.40f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.18f, 0.30f, 0.50f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.35f, 0.62f, 0.98f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.55f, 0.75f, 1.0f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(0.45f, 0.70f, 1.0f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.22f, 0.30f, 0.42f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.38f, 0.55f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.30f, 0.42f, 0.62f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.24f, 0.45f, 0.75f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.20f, 0.38f, 0.65f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.22f, 0.42f, 0.72f, 1.0f);
  c[ImGuiCol_ScrollbarGrab] = ImVec4(0.45f, 0.47f, 0.52f, 1.0f);
  c[ImGuiCol_ScrollbarGrabHovered] = ImVec4(0.55f, 0.57f, 0.62f, 1.0f);
  c[ImGuiCol_ScrollbarGrabActive] = ImVec4(0.65f, 0.67f, 0.72f, 1.0f);
  // The keyboard's focus ring (F6, then the arrows): the page's amber, plain
  // against the blue frames and headers where ImGui's own blue was not.
  c[ImGuiCol_NavHighlight] = ImVec4(1.0f, 0.75f, 0.28f, 1.0f);
}

// Dark text on light grey panels, white fields with a dark border, a dark
// blue for what is checked, grabbed or focused. Dear ImGui's light style
// underneath, darkened where its ratios fell short (its TextDisabled,
// borders, check mark and scrollbar are under 3:1 on its own panels).
void projectorColours(ImVec4* c) {
  const ImVec4 textInk(0.05f, 0.05f, 0.06f, 1.0f);
  const ImVec4 panel(0.96f, 0.96f, 0.96f, 1.0f);
  const ImVec4 edge(0.30f, 0.30f, 0.33f, 1.0f);
  const ImVec4 accent(0.05f, 0.30f, 0.70f, 1.0f);
  const ImVec4 blue(0.26f, 0.59f, 0.98f, 1.0f);
  c[ImGuiCol_Text] = textInk;
  c[ImGuiCol_TextDisabled] = ImVec4(0.28f, 0.28f, 0.30f, 1.0f);
  c[ImGuiCol_WindowBg] = panel;
  c[ImGuiCol_ChildBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  c[ImGuiCol_PopupBg] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.91f, 0.91f, 0.92f, 1.0f);
  c[ImGuiCol_Border] = edge;
  c[ImGuiCol_BorderShadow] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  c[ImGuiCol_FrameBg] = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.86f, 0.91f, 0.99f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.82f, 0.89f, 0.99f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.88f, 0.88f, 0.89f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.78f, 0.84f, 0.93f, 1.0f);
  c[ImGuiCol_TitleBgCollapsed] = ImVec4(0.88f, 0.88f, 0.89f, 1.0f);
  c[ImGuiCol_CheckMark] = accent;
  // A mid blue: 3:1 against the field, and the value text over it still 4.5:1.
  c[ImGuiCol_SliderGrab] = ImVec4(0.20f, 0.50f, 0.90f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.15f, 0.45f, 0.88f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.86f, 0.90f, 0.97f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(blue.x, blue.y, blue.z, 0.55f);
  c[ImGuiCol_ButtonActive] = blue;
  c[ImGuiCol_Header] = ImVec4(0.80f, 0.86f, 0.95f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(blue.x, blue.y, blue.z, 0.55f);
  c[ImGuiCol_HeaderActive] = blue;
  c[ImGuiCol_Separator] = ImVec4(0.55f, 0.55f, 0.58f, 1.0f);
  c[ImGuiCol_ScrollbarBg] = ImVec4(0.92f, 0.92f, 0.92f, 1.0f);
  c[ImGuiCol_ScrollbarGrab] = ImVec4(0.45f, 0.45f, 0.47f, 1.0f);
  c[ImGuiCol_ScrollbarGrabHovered] = ImVec4(0.35f, 0.35f, 0.37f, 1.0f);
  c[ImGuiCol_ScrollbarGrabActive] = ImVec4(0.25f, 0.25f, 0.27f, 1.0f);
  c[ImGuiCol_ResizeGrip] = ImVec4(0.35f, 0.35f, 0.37f, 0.60f);
  c[ImGuiCol_PlotLines] = textInk;
  c[ImGuiCol_PlotHistogram] = ImVec4(0.55f, 0.75f, 0.98f, 1.0f);
  c[ImGuiCol_TableHeaderBg] = ImVec4(0.84f, 0.88f, 0.95f, 1.0f);
  c[ImGuiCol_TableBorderStrong] = edge;
  c[ImGuiCol_TableBorderLight] = ImVec4(0.70f, 0.70f, 0.72f, 1.0f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.0f, 0.0f, 0.0f, 0.05f);
  c[ImGuiCol_TextSelectedBg] = ImVec4(blue.x, blue.y, blue.z, 0.35f);
  c[ImGuiCol_NavHighlight] = accent;
}

// White on black, saturated yellow for what is checked, grabbed or focused:
// legible from the back of a lecture hall. A hovered or pressed button or
// menu item is dark amber, not yellow: the text on it stays white, and white
// on yellow is 1.4:1.
void highContrastColours(ImVec4* c) {
  const ImVec4 black(0.0f, 0.0f, 0.0f, 1.0f);
  const ImVec4 white(1.0f, 1.0f, 1.0f, 1.0f);
  const ImVec4 yellow(1.0f, 0.85f, 0.0f, 1.0f);
  const ImVec4 amber(0.40f, 0.33f, 0.0f, 1.0f);
  const ImVec4 deepAmber(0.50f, 0.41f, 0.0f, 1.0f);
  const ImVec4 grey(0.22f, 0.22f, 0.22f, 1.0f);
  const ImVec4 lightGrey(0.35f, 0.35f, 0.35f, 1.0f);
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
  c[ImGuiCol_TitleBgCollapsed] = black;
  c[ImGuiCol_CheckMark] = yellow;
  c[ImGuiCol_SliderGrab] = yellow;
  c[ImGuiCol_SliderGrabActive] = white;
  c[ImGuiCol_Button] = grey;
  c[ImGuiCol_ButtonHovered] = amber;
  c[ImGuiCol_ButtonActive] = deepAmber;
  c[ImGuiCol_Header] = grey;
  c[ImGuiCol_HeaderHovered] = amber;
  c[ImGuiCol_HeaderActive] = deepAmber;
  c[ImGuiCol_Separator] = white;
  c[ImGuiCol_ScrollbarBg] = black;
  c[ImGuiCol_ScrollbarGrab] = ImVec4(0.60f, 0.60f, 0.60f, 1.0f);
  c[ImGuiCol_ScrollbarGrabHovered] = ImVec4(0.75f, 0.75f, 0.75f, 1.0f);
  c[ImGuiCol_ScrollbarGrabActive] = white;
  c[ImGuiCol_PlotHistogram] = deepAmber;
  c[ImGuiCol_TableHeaderBg] = grey;
  c[ImGuiCol_TableRowBgAlt] = ImVec4(0.12f, 0.12f, 0.12f, 1.0f);
  c[ImGuiCol_TextSelectedBg] = ImVec4(0.0f, 0.35f, 0.75f, 1.0f);
  c[ImGuiCol_NavHighlight] = yellow;
}

ThemeColours darkThemeColours() {
  ThemeColours t;
  t.errorText = ImVec4(1.0f, 0.45f, 0.4f, 1.0f);
  t.warningText = ImVec4(1.0f, 0.8f, 0.4f, 1.0f);
  t.successText = ImVec4(0.35f, 0.9f, 0.4f, 1.0f);  // the challenge caption's Matched! green
  t.markedNumber = ImVec4(1.0f, 0.45f, 0.35f, 1.0f);
  t.correctNormal = bytes(90, 230, 90);  // render/teach_overlays' kCorrectNormalColour
  t.wrongNormal = bytes(255, 140, 60);   // and kWrongNormalColour
  t.errorLineBg = bytes(230, 70, 60, 70);
  t.errorLineNumber = ImVec4(1.0f, 0.62f, 0.58f, 1.0f);
  t.noticeErrorBg = bytes(120, 25, 25, 235);
  t.noticeErrorBorder = bytes(255, 90, 90);
  t.noticeErrorText = ImVec4(1.0f, 0.75f, 0.75f, 1.0f);
  t.noticeInfoBg = bytes(25, 45, 70, 235);
  t.noticeInfoBorder = bytes(90, 150, 230);
  t.plotPhong = bytes(255, 255, 255);
  t.plotBlinnSame = bytes(110, 255, 120);
  t.plotMatched = bytes(255, 170, 40);
  t.plotBroad = bytes(90, 160, 255, 170);
  t.plotMetals = bytes(255, 210, 90, 150);
  t.plotHalfWidth = bytes(255, 110, 110);
  t.plotGrid = bytes(255, 255, 255, 40);
  t.plotGridHalf = bytes(255, 255, 255, 110);
  t.plotAxis = bytes(255, 255, 255, 170);
  t.bandBroad = bytes(90, 160, 255, 200);
  t.bandMetals = bytes(255, 190, 60, 220);
  // render/surface_probe's arrows.
  t.vectorN = bytes(255, 220, 40);
  t.vectorL = bytes(255, 110, 60);
  t.vectorV = bytes(60, 210, 255);
  t.vectorR = bytes(240, 90, 230);
  t.vectorH = bytes(110, 255, 120);
  return t;
}

// The same meanings in darker inks for the light panels: each hue kept
// (the probe's n is still gold, l orange), each at 4.5:1 on the panel as
// text, 3:1 as a line.
ThemeColours projectorThemeColours() {
  ThemeColours t;
  t.errorText = ImVec4(0.70f, 0.0f, 0.0f, 1.0f);
  t.warningText = ImVec4(0.50f, 0.30f, 0.0f, 1.0f);
  t.successText = ImVec4(0.0f, 0.42f, 0.10f, 1.0f);
  t.markedNumber = ImVec4(0.70f, 0.10f, 0.0f, 1.0f);
  t.correctNormal = ImVec4(0.0f, 0.45f, 0.0f, 1.0f);
  t.wrongNormal = ImVec4(0.70f, 0.28f, 0.0f, 1.0f);
  t.errorLineBg = ImVec4(0.90f, 0.20f, 0.15f, 0.22f);
  t.errorLineNumber = ImVec4(0.70f, 0.0f, 0.0f, 1.0f);
  t.noticeErrorBg = ImVec4(1.0f, 0.89f, 0.88f, 0.96f);
  t.noticeErrorBorder = ImVec4(0.70f, 0.0f, 0.0f, 1.0f);
  t.noticeErrorText = ImVec4(0.60f, 0.0f, 0.0f, 1.0f);
  t.noticeInfoBg = ImVec4(0.89f, 0.93f, 1.0f, 0.96f);
  t.noticeInfoBorder = ImVec4(0.10f, 0.35f, 0.75f, 1.0f);
  t.plotPhong = ImVec4(0.05f, 0.05f, 0.06f, 1.0f);
  t.plotBlinnSame = ImVec4(0.0f, 0.50f, 0.10f, 1.0f);
  t.plotMatched = ImVec4(0.80f, 0.40f, 0.0f, 1.0f);
  t.plotBroad = ImVec4(0.20f, 0.40f, 0.85f, 1.0f);
  t.plotMetals = ImVec4(0.65f, 0.45f, 0.0f, 1.0f);
  t.plotHalfWidth = ImVec4(0.75f, 0.0f, 0.0f, 1.0f);
  t.plotGrid = ImVec4(0.0f, 0.0f, 0.0f, 0.15f);
  t.plotGridHalf = ImVec4(0.0f, 0.0f, 0.0f, 0.40f);
  t.plotAxis = ImVec4(0.25f, 0.25f, 0.27f, 1.0f);
  t.bandBroad = ImVec4(0.20f, 0.45f, 0.90f, 1.0f);
  t.bandMetals = ImVec4(0.72f, 0.42f, 0.0f, 1.0f);
  t.vectorN = ImVec4(0.50f, 0.38f, 0.0f, 1.0f);
  t.vectorL = ImVec4(0.75f, 0.25f, 0.0f, 1.0f);
  t.vectorV = ImVec4(0.0f, 0.40f, 0.62f, 1.0f);
  t.vectorR = ImVec4(0.62f, 0.10f, 0.58f, 1.0f);
  t.vectorH = ImVec4(0.0f, 0.45f, 0.10f, 1.0f);
  return t;
}

ThemeColours highContrastThemeColours() {
  ThemeColours t = darkThemeColours();
  t.errorText = ImVec4(1.0f, 0.5f, 0.5f, 1.0f);
  t.warningText = ImVec4(1.0f, 0.85f, 0.0f, 1.0f);
  t.successText = ImVec4(0.4f, 1.0f, 0.4f, 1.0f);
  t.markedNumber = ImVec4(1.0f, 0.5f, 0.4f, 1.0f);
  t.correctNormal = ImVec4(0.4f, 1.0f, 0.4f, 1.0f);
  t.wrongNormal = ImVec4(1.0f, 0.6f, 0.3f, 1.0f);
  t.errorLineBg = ImVec4(0.8f, 0.1f, 0.1f, 0.45f);
  t.errorLineNumber = ImVec4(1.0f, 0.72f, 0.72f, 1.0f);
  t.noticeErrorBg = ImVec4(0.30f, 0.0f, 0.0f, 1.0f);
  t.noticeErrorBorder = ImVec4(1.0f, 0.4f, 0.4f, 1.0f);
  t.noticeInfoBg = ImVec4(0.0f, 0.0f, 0.0f, 1.0f);
  t.noticeInfoBorder = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  t.plotBroad = ImVec4(0.45f, 0.70f, 1.0f, 1.0f);
  t.plotMetals = ImVec4(1.0f, 0.85f, 0.3f, 1.0f);
  t.plotHalfWidth = ImVec4(1.0f, 0.45f, 0.45f, 1.0f);
  t.plotGrid = ImVec4(1.0f, 1.0f, 1.0f, 0.25f);
  t.plotGridHalf = ImVec4(1.0f, 1.0f, 1.0f, 0.5f);
  t.plotAxis = ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
  t.bandBroad = ImVec4(0.45f, 0.70f, 1.0f, 1.0f);
  t.bandMetals = ImVec4(1.0f, 0.85f, 0.0f, 1.0f);
  return t;
}

}  // namespace

std::string_view key(Theme t) {
  switch (t) {
    case Theme::Dark: return "dark";
    case Theme::Projector: return "projector";
    case Theme::HighContrast: return "high-contrast";
  }
  return "dark";
}

std::optional<Theme> fromKey(std::string_view k) {
  for (Theme t : kThemes) {
    if (key(t) == k) {
      return t;
    }
  }
  return std::nullopt;
}

const char* description(Theme t) {
  switch (t) {
    case Theme::Dark: return i18n::trNoop("Light text on dark panels");
    case Theme::Projector:
      return i18n::trNoop("Dark text on light panels: what a washed-out projector in a lit room shows best");
    case Theme::HighContrast: return i18n::trNoop("White on black, yellow for what is checked or grabbed");
  }
  return "";
}

std::string_view name(Theme t) {
  switch (t) {
    case Theme::Dark: return i18n::trNoop("Dark");
    case Theme::Projector: return i18n::trNoop("Projector (light)");
    case Theme::HighContrast: return i18n::trNoop("High contrast");
  }
  return i18n::trNoop("Dark");
}

void apply(ImGuiStyle& style, Theme t) {
  ImVec4* c = style.Colors;
  switch (t) {
    case Theme::Dark:
      ImGui::StyleColorsDark(&style);
      darkColours(c);
      break;
    case Theme::Projector:
      ImGui::StyleColorsLight(&style);
      projectorColours(c);
      break;
    case Theme::HighContrast:
      ImGui::StyleColorsDark(&style);
      highContrastColours(c);
      break;
  }
  // A control's boundary is its frame's border in every theme: a fill alone
  // is too close to the panel (1.4.11).
  style.FrameBorderSize = 1.0f;
  style.WindowBorderSize = t == Theme::HighContrast ? 2.0f : 1.0f;
}

// ImGui's io.UserData is the application's own slot in the context; it
// points at the theme's entry of kThemes (a constant), so the panels'
// colours follow the context as ImGui's style does, with no state of ours.
void makeCurrent(Theme t) {
  for (const Theme& entry : kThemes) {
    if (entry == t) {
      ImGui::GetIO().UserData = const_cast<Theme*>(&entry);
    }
  }
}

Theme current() {
  if (ImGui::GetCurrentContext() == nullptr) {
    return Theme::Dark;
  }
  const void* data = ImGui::GetIO().UserData;
  return data ? *static_cast<const Theme*>(data) : Theme::Dark;
}

const ThemeColours& colours(Theme t) {
  static const ThemeColours dark = darkThemeColours();
  static const ThemeColours projector = projectorThemeColours();
  static const ThemeColours highContrast = highContrastThemeColours();
  switch (t) {
    case Theme::Dark: return dark;
    case Theme::Projector: return projector;
    case Theme::HighContrast: return highContrast;
  }
  return dark;
}

const ThemeColours& colours() {
  return colours(current());
}

bool menu(Theme& t) {
  const Theme before = t;
  if (widgets::beginMenu(trLabel("Theme"))) {  // the page's mirror lists it, as the other menus
    for (Theme option : kThemes) {
      // name() is a literal: trLabel keeps the English name as the item's ID.
      if (widgets::menuItem(trLabel(name(option).data()), nullptr, t == option)) {
        t = option;
      }
      widgets::tooltip(i18n::tr(description(option)));
    }
    widgets::endMenu();
  }
  return t != before;
}

}  // namespace lightlab::theme

#include "ui/show_code_window.hpp"

#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>

#include <cstdio>

#include <algorithm>
#include <string_view>

namespace lightlab {

using i18n::tr;

namespace {

// The widest line of `text` as the UI font draws it.
float widestLine(const std::string& text) {
  float widest = 0.0f;
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    const std::string_view line = rest.substr(0, end);
    widest = std::max(widest, ImGui::CalcTextSize(line.data(), line.data() + line.size()).x);
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return widest;
}

// A shader's row: its name and length, Copy; then the text itself.
// `title` and `copyName` are translated.
bool shaderField(const char* id, const char* title, const char* copyName, const std::string& text, float width,
                 float height) {
  ImGui::AlignTextToFramePadding();
  char heading[160];
  const int lines = lineCount(text);
  // TRANSLATORS: a shader's heading in Teach > Show code: "Vertex shader: 12 lines".
  std::snprintf(heading, sizeof heading, i18n::trn("%s: %d line", "%s: %d lines", lines), title, lines);
  widgets::text(heading);
  ImGui::PushID(id);
  // Copy beside the heading where both fit in the field's width, else under it.
  const char* copyLabel = trLabel("Copy");
  const float end = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x +
                    widgets::buttonWidth(copyLabel);
  if (end <= ImGui::GetCursorStartPos().x + width) {
    ImGui::SameLine();
  }
  const bool copy = widgets::button(copyLabel, 0.0f, 0.0f, copyName);
  ImGui::PopID();
  widgets::tooltip(tr("Copy it to the clipboard, to paste into your own page"));
  widgets::codeText((std::string("##") + id).c_str(), text, width, height, title);
  return copy;
}

constexpr const char* kIntro = i18n::trNoop(
    "The shaders File > Export as WebGL page... writes for this scene (GLSL ES 1.00, for WebGL 1 and 2). "
    "They follow the scene's lighting and lights as you change them.");

}  // namespace

int lineCount(const std::string& text) {
  if (text.empty()) {
    return 0;
  }
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + (text.back() == '\n' ? 0 : 1);
}

ShaderCopy showCodeWindow(const ShaderCode& code, TeachState& teach, const ToolWindowArea& area) {
  if (!teach.codeOpen) {
    return ShaderCopy::None;
  }
  const ImGuiStyle& style = ImGui::GetStyle();
  const float font = ImGui::GetFontSize();
  const float line = ImGui::GetTextLineHeight();
  const bool haveCode = code.vertex && code.fragment && code.error.empty();

  // As wide as the longest line up to half the view (a wide view shows
  // whole lines, a narrow one wraps the longer ones), the rest of the view
  // for the scene the code draws.
  const float field = [&] {
    const float widest = haveCode ? std::max(widestLine(*code.vertex), widestLine(*code.fragment)) : font * 24.0f;
    // Room for the window's own scroll bar, should the boxes not fit its height.
    const float room = area.view.width - 2.0f * (style.ItemSpacing.x + style.WindowPadding.x) - style.ScrollbarSize;
    const float most = std::min(room, std::max(font * 24.0f, area.view.width * 0.5f));
    return std::min(widest + 2.0f * style.WindowPadding.x + style.ScrollbarSize + 2.0f, most);
  }();
  // Both boxes within the view's height (placeToolWindow's limit), the
  // vertex shader's at most a third of the lines: the fragment shader is
  // where the equation is. Wrapped or longer code scrolls inside its box.
  const float most = area.view.height - area.reservedTop - 2.0f * style.ItemSpacing.x;
  const float intro = ImGui::CalcTextSize(tr(kIntro), nullptr, false, field).y;
  const float chrome = ImGui::GetFrameHeight() + 2.0f * style.WindowPadding.y + intro +
                       2.0f * ImGui::GetFrameHeightWithSpacing() + 4.0f * style.WindowPadding.y +
                       6.0f * style.ItemSpacing.y;
  const int budget = std::max(8, static_cast<int>((most - chrome) / line));
  const int vertexLines = haveCode ? std::clamp(lineCount(*code.vertex), 3, std::max(3, budget / 3)) : 0;
  const int fragmentLines = haveCode ? std::clamp(lineCount(*code.fragment), 3, std::max(3, budget - vertexLines)) : 0;
  const auto height = [&](int lines) { return static_cast<float>(lines) * line + 2.0f * style.WindowPadding.y; };

  ShaderCopy copy = ShaderCopy::None;
  // In the view, never over the sidebar: its Lighting model and Lights
  // panels are what the code follows.
  const char* title = trLabel("Show code");
  const int flags = placeToolWindow(title, area, field + 2.0f * style.WindowPadding.x,
                                    chrome + height(vertexLines) + height(fragmentLines), false);
  if (ImGui::Begin(title, &teach.codeOpen, flags)) {
    widgets::windowHeading(tr("Show code"), &teach.codeOpen);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + field);
    widgets::text(tr(kIntro));
    if (!haveCode) {
      widgets::textColored(
          theme::colours().errorText,
          formatted(tr("No shaders: %s"), code.error.empty() ? tr("not made yet") : code.error.c_str()));
    }
    ImGui::PopTextWrapPos();
    if (haveCode) {
      if (shaderField("vertex", tr("Vertex shader"), tr("Copy the vertex shader"), *code.vertex, field,
                      height(vertexLines))) {
        copy = ShaderCopy::Vertex;
      }
      if (shaderField("fragment", tr("Fragment shader"), tr("Copy the fragment shader"), *code.fragment, field,
                      height(fragmentLines))) {
        copy = ShaderCopy::Fragment;
      }
    }
  }
  ImGui::End();
  return copy;
}

}  // namespace lightlab

#include "ui/widgets.hpp"

#include "labels/number_text.hpp"

#include <imgui.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lightlab::widgets {

namespace {

// A typed-in value, kept within what a scene file may hold.
float keepInFileLimits(float value, const ParameterRange& range) {
  return static_cast<float>(std::clamp(static_cast<double>(value), range.fileMin(), range.fileMax()));
}

// Where ImGui's horizontal slider puts the grab centre for position u in
// [0,1] (imgui_widgets.cpp, SliderBehaviorT: 2 px padding, GrabMinSize grab).
float sliderX(const ImVec2& min, const ImVec2& max, float u) {
  const float padding = 2.0f;
  const float grab = ImGui::GetStyle().GrabMinSize;
  const float usable = (max.x - min.x) - 2.0f * padding - grab;
  return min.x + padding + grab * 0.5f + u * usable;
}

// The digits after the point a printf format such as "%.2f" or "%.1f°"
// shows (ImGui's default of 3 when it names none).
int decimalsOf(const char* format) {
  const char* dot = format ? std::strstr(format, "%.") : nullptr;
  if (!dot) {
    return 3;
  }
  return std::max(0, std::atoi(dot + 2));
}

// The value as the slider shows it: a value that rounds to zero is shown
// as 0.00, not -0.00 (the scene keeps it until the slider moves).
float shownValue(float value, const char* format) {
  return static_cast<float>(displayed(value, decimalsOf(format)));
}

}  // namespace

bool ctrlClickedNext(const char* id, float width) {
  if (!ImGui::GetIO().KeyCtrl) {
    return false;
  }
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::PushID(id);
  const bool clicked = ImGui::InvisibleButton("##reset", ImVec2(std::max(1.0f, width), ImGui::GetFrameHeight()));
  ImGui::PopID();
  // The slider goes where the button went; it is not hovered under Ctrl
  // (the button is, being first), so it never sees the click.
  ImGui::SetCursorScreenPos(at);
  return clicked;
}

float labelColumn() {
  return ImGui::GetFontSize() * 7.0f;
}

bool logSlider(const char* label, float* value, const ParameterRange& range, std::span<const SliderBand> bands) {
  ImGui::PushID(label);
  const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
  const float fieldWidth = ImGui::GetFontSize() * 5.0f;
  // Row 1: the name, and a field for an exact value at the right.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(label);
  ImGui::SameLine(ImGui::GetContentRegionMax().x - fieldWidth);
  ImGui::SetNextItemWidth(fieldWidth);
  bool changed = false;
  float typed = *value;
  if (ImGui::InputFloat("##exact", &typed, 0.0f, 0.0f, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue)) {
    *value = glm::clamp(typed, range.min, range.max);
    changed = true;
  }
  tooltip("Type an exact value and press Enter");

  // Row 2: the slider over the whole width, moving in log space.
  float u = valueToLogSlider(range, *value);
  char shown[64];
  std::snprintf(shown, sizeof shown, *value < 10.0f ? "%.2f" : (*value < 1000.0f ? "%.1f" : "%.0f"),
                static_cast<double>(*value));
  if (ctrlClickedNext("##log", ImGui::GetContentRegionAvail().x)) {
    *value = range.defaultValue;
    changed = true;
  }
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderFloat("##log", &u, 0.0f, 1.0f, shown, ImGuiSliderFlags_NoInput)) {
    *value = logSliderToValue(range, u);
    changed = true;
  }
  const ImVec2 min = ImGui::GetItemRectMin();
  const ImVec2 max = ImGui::GetItemRectMax();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // Bands along the frame's lower edge, so the value text stays legible.
  const float bandHeight = std::max(3.0f, (max.y - min.y) * 0.2f);
  for (const SliderBand& b : bands) {
    const float x0 = sliderX(min, max, valueToLogSlider(range, b.from));
    const float x1 = sliderX(min, max, valueToLogSlider(range, b.to));
    draw->AddRectFilled(ImVec2(x0, max.y - bandHeight), ImVec2(x1, max.y), b.colour);
  }

  // Row 3: decade ticks.
  const float lineHeight = ImGui::GetTextLineHeight();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImU32 tickColour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  ImGui::Dummy(ImVec2(max.x - min.x, lineHeight * 1.1f));
  for (float decade = std::max(1.0f, range.min); decade <= range.max * 1.0001f; decade *= 10.0f) {
    const float x = sliderX(min, max, valueToLogSlider(range, decade));
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + lineHeight * 0.3f), tickColour);
    char text[16];
    if (decade >= 1000.0f) {
      std::snprintf(text, sizeof text, "%gk", static_cast<double>(decade / 1000.0f));
    } else {
      std::snprintf(text, sizeof text, "%g", static_cast<double>(decade));
    }
    const float w = ImGui::CalcTextSize(text).x;
    const float tx = std::clamp(x - w * 0.5f, min.x, max.x - w);
    draw->AddText(ImVec2(tx, origin.y + lineHeight * 0.2f), tickColour, text);
  }
  // Row 4: what the bands mean.
  for (const SliderBand& b : bands) {
    if (&b != bands.data()) {
      ImGui::SameLine(0.0f, ImGui::GetFontSize());
    }
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float box = lineHeight * 0.7f;
    draw->AddRectFilled(ImVec2(p.x, p.y + (lineHeight - box) * 0.5f),
                        ImVec2(p.x + box, p.y + (lineHeight + box) * 0.5f), b.colour, 2.0f);
    ImGui::Dummy(ImVec2(box + spacing, lineHeight));
    ImGui::SameLine(0.0f, 0.0f);
    ImGui::TextDisabled("%s", b.label);
  }
  ImGui::PopID();
  return changed;
}

bool slider(const char* label, float* value, const ParameterRange& range, const char* format,
            std::optional<float> resetTo) {
  if (ctrlClickedNext(label, ImGui::CalcItemWidth())) {
    const float reset = resetTo.value_or(range.defaultValue);
    const bool changed = *value != reset;
    *value = reset;
    ImGui::SliderFloat(label, value, range.min, range.max, format);  // drawn, not hovered
    return changed;
  }
  float shown = shownValue(*value, format);
  const bool changed = ImGui::SliderFloat(label, &shown, range.min, range.max, format,
                                          range.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  if (changed) {
    *value = keepInFileLimits(shown, range);
  }
  return changed;
}

bool slider3(const char* label, glm::vec3* value, const ParameterRange& range, const char* format,
             std::optional<glm::vec3> resetTo) {
  if (ctrlClickedNext(label, ImGui::CalcItemWidth())) {
    const glm::vec3 reset = resetTo.value_or(glm::vec3(range.defaultValue));
    const bool changed = *value != reset;
    *value = reset;
    ImGui::SliderFloat3(label, &value->x, range.min, range.max, format);
    return changed;
  }
  glm::vec3 shown(shownValue(value->x, format), shownValue(value->y, format), shownValue(value->z, format));
  const bool changed = ImGui::SliderFloat3(label, &shown.x, range.min, range.max, format);
  if (changed) {
    // Only the components the slider moved: the others keep their exact value.
    for (int c = 0; c < 3; ++c) {
      if (shown[c] != shownValue((*value)[c], format)) {
        (*value)[c] = keepInFileLimits(shown[c], range);
      }
    }
  }
  return changed;
}

bool colour3(const char* label, glm::vec3* value, const ParameterRange& range) {
  const bool changed = ImGui::ColorEdit3(label, &value->x, ImGuiColorEditFlags_Float);
  if (changed) {
    *value = glm::clamp(*value, range.min, range.max);
  }
  return changed;
}

bool intensity3(const char* label, glm::vec3* value, const ParameterRange& range) {
  const bool changed = ImGui::ColorEdit3(label, &value->x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
  if (changed) {
    *value = glm::clamp(*value, range.min, range.max);
  }
  return changed;
}

void sameLineIfFits(const char* nextLabel, float rowWidth) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float next =
      ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(nextLabel, nullptr, true).x;
  const float end = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + style.ItemSpacing.x + next;
  if (end <= ImGui::GetCursorStartPos().x + rowWidth) {
    ImGui::SameLine();
  }
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  tooltip(text);
}

void tooltip(const char* text) {
  tooltip(std::string_view(text));
}

void tooltip(std::string_view text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text.data(), text.data() + text.size());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace lightlab::widgets

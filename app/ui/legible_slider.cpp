#include "ui/legible_slider.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // DataTypeFormatString, TempInputIsActive, PushMultiItemsWidths: as SliderScalar draws

#include <algorithm>
#include <cmath>

namespace lightlab::widgets {

namespace {

// Draws the value of the slider just submitted again, where and as
// SliderScalar drew it (centred in the frame, clipped to it), over a ring of
// the frame's colour in its state (hovered, held). `frameWidth` is the
// frame's width, read before the slider consumed SetNextItemWidth.
void ringValue(float frameWidth, ImGuiDataType type, const void* value, const char* format) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const ImGuiID id = ImGui::GetItemID();
  if (ImGui::GetCurrentWindow()->SkipItems || !ImGui::IsItemVisible() || ImGui::TempInputIsActive(id)) {
    return;  // not drawn, or being typed into: ImGui drew a text field instead
  }
  char text[64];
  const char* end = text + ImGui::DataTypeFormatString(text, IM_ARRAYSIZE(text), type, value, format);
  end = ImGui::FindRenderedTextEnd(text, end);

  const ImVec2 min = ImGui::GetItemRectMin();
  const ImVec2 max(min.x + frameWidth, min.y + ImGui::GetFrameHeight());
  const ImVec2 size = ImGui::CalcTextSize(text, end);
  const ImVec2 at(std::max(min.x, min.x + (max.x - min.x - size.x) * 0.5f),
                  std::max(min.y, min.y + (max.y - min.y - size.y) * 0.5f));
  const ImVec4 clip(min.x, min.y, max.x, max.y);
  const ImU32 field = ImGui::GetColorU32(g.ActiveId == id    ? ImGuiCol_FrameBgActive
                                         : g.HoveredId == id ? ImGuiCol_FrameBgHovered
                                                             : ImGuiCol_FrameBg);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // Two pixels at 16 px text, four at presentation mode's 32: one pixel
  // would be no wider than a glyph's anti-aliased rim, leaving a blend of
  // field and grab against the digits rather than the field.
  const int reach = std::max(2, static_cast<int>(std::lround(g.FontSize / 8.0f)));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx != 0 || dy != 0) {
        const ImVec2 p(at.x + static_cast<float>(dx), at.y + static_cast<float>(dy));
        draw->AddText(g.Font, g.FontSize, p, field, text, end, 0.0f, &clip);
      }
    }
  }
  draw->AddText(g.Font, g.FontSize, at, ImGui::GetColorU32(ImGuiCol_Text), text, end, 0.0f, &clip);
}

}  // namespace

bool legibleSliderFloat(const char* label, float* value, float min, float max, const char* format,
                        ImGuiSliderFlags flags) {
  const float width = ImGui::CalcItemWidth();
  const bool changed = ImGui::SliderFloat(label, value, min, max, format, flags);
  ringValue(width, ImGuiDataType_Float, value, format);
  return changed;
}

bool legibleSliderInt(const char* label, int* value, int min, int max, const char* format, ImGuiSliderFlags flags) {
  const float width = ImGui::CalcItemWidth();
  const bool changed = ImGui::SliderInt(label, value, min, max, format, flags);
  ringValue(width, ImGuiDataType_S32, value, format);
  return changed;
}

// SliderScalarN's layout and ID stack, one legible slider per component.
bool legibleSliderFloat3(const char* label, float value[3], float min, float max, const char* format,
                         ImGuiSliderFlags flags) {
  if (ImGui::GetCurrentWindow()->SkipItems) {
    return false;
  }
  const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
  bool changed = false;
  ImGui::BeginGroup();
  ImGui::PushID(label);
  ImGui::PushMultiItemsWidths(3, ImGui::CalcItemWidth());
  for (int i = 0; i < 3; ++i) {
    ImGui::PushID(i);
    if (i > 0) {
      ImGui::SameLine(0.0f, spacing);
    }
    changed |= legibleSliderFloat("", &value[i], min, max, format, flags);
    ImGui::PopID();
    ImGui::PopItemWidth();
  }
  ImGui::PopID();
  const char* labelEnd = ImGui::FindRenderedTextEnd(label);
  if (label != labelEnd) {
    ImGui::SameLine(0.0f, spacing);
    ImGui::TextEx(label, labelEnd);
  }
  ImGui::EndGroup();
  return changed;
}

}  // namespace lightlab::widgets

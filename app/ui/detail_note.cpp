#include "ui/detail_note.hpp"

#include <imgui.h>

namespace lightlab {

void detailNote(const ViewRect& view, const std::string& text) {
  const float pad = ImGui::GetFontSize() * 0.5f;
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  const ImVec2 at(view.x + view.width - size.x - pad, view.y + pad);
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  // A dark rim first so the text reads on a white background as on black.
  list->AddText(ImVec2(at.x + 1.0f, at.y + 1.0f), IM_COL32(0, 0, 0, 200), text.c_str());
  list->AddText(at, IM_COL32(235, 235, 235, 230), text.c_str());
}

}  // namespace lightlab

// The Model file panel: which glTF file the object shows, what the loader
// said about it, and how missing normals are generated.
#include "ui/model_file_panel.hpp"
#include "ui/theme_colours.hpp"

#include "ui/widgets.hpp"

#include <imgui.h>

#include <filesystem>

namespace lightlab {

bool modelFilePanel(UiState& ui, UiActions& actions) {
  ModelFileUi& m = ui.model;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(std::filesystem::path(m.path).filename().string().c_str());
  widgets::tooltip(m.path.c_str());
  bool generated = false;
  for (const std::string& n : m.notices) {
    generated |= n.find("normals were generated") != std::string::npos;
  }
  if (generated) {
    ImGui::TextColored(theme::colours().warningText, "Normals were generated (the file has none):");
  }
  ImGui::PopTextWrapPos();

  ImGui::BeginDisabled(!generated);
  bool edited = false;
  if (widgets::radio("Normals", "Flat", m.flatNormals)) {
    m.flatNormals = true;
    edited = true;
  }
  widgets::tooltip("Each triangle its own normal: facets show");
  ImGui::SameLine();
  if (widgets::radio("Normals", "Smooth", !m.flatNormals)) {
    m.flatNormals = false;
    edited = true;
  }
  widgets::tooltip("Averaged over the triangles around a vertex whose normals are within the crease angle");
  ImGui::BeginDisabled(m.flatNormals);
  widgets::rangeSlider("Crease angle", &m.smoothingAngleDeg, 0.0f, 180.0f, "%.0f°");
  // The model is generated again when the slider is let go, not at every step.
  edited |= ImGui::IsItemDeactivatedAfterEdit();
  widgets::tooltip("Faces meeting at a sharper angle keep a hard edge; 180° smooths everything");
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  if (!generated) {
    ImGui::TextDisabled("The file has its own normals.");
  }
  if (!m.notices.empty()) {
    ImGui::Spacing();
    ImGui::TextUnformatted("Loader notices");
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& n : m.notices) {
      ImGui::Bullet();
      ImGui::TextWrapped("%s", n.c_str());
    }
    ImGui::PopTextWrapPos();
  }
  actions.modelNormalsChanged |= edited;
  return edited;
}

}  // namespace lightlab

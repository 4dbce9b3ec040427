// The Model file panel: which glTF file the object shows, what the loader
// said about it, and how missing normals are generated.
#include "ui/model_file_panel.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"

#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

#include <imgui.h>

#include <filesystem>

namespace lightlab {

using i18n::tr;

bool modelFilePanel(UiState& ui, UiActions& actions) {
  ModelFileUi& m = ui.model;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(std::filesystem::path(m.path).filename().string().c_str());
  widgets::tooltip(m.path.c_str());
  bool generated = false;
  // The loader's notices are English (app/assets): this one is found by its words.
  for (const std::string& n : m.notices) {
    generated |= n.find("normals were generated") != std::string::npos;
  }
  if (generated) {
    ImGui::TextColored(theme::colours().warningText, "%s", tr("Normals were generated (the file has none):"));
  }
  ImGui::PopTextWrapPos();

  ImGui::BeginDisabled(!generated);
  bool edited = false;
  const char* group = tr("Normals");
  if (widgets::radio(group, trLabel("Flat"), m.flatNormals)) {
    m.flatNormals = true;
    edited = true;
  }
  widgets::tooltip(tr("Each triangle its own normal: facets show"));
  widgets::sameLineOrWrap(widgets::choiceWidth(trLabel("Smooth")));
  if (widgets::radio(group, trLabel("Smooth"), !m.flatNormals)) {
    m.flatNormals = false;
    edited = true;
  }
  widgets::tooltip(tr("Averaged over the triangles around a vertex whose normals are within the crease angle"));
  ImGui::BeginDisabled(m.flatNormals);
  widgets::rangeSlider(trLabel("Crease angle"), &m.smoothingAngleDeg, 0.0f, 180.0f, "%.0f°");
  // The model is generated again when the slider is let go, not at every step.
  edited |= ImGui::IsItemDeactivatedAfterEdit();
  widgets::tooltip(tr("Faces meeting at a sharper angle keep a hard edge; 180° smooths everything"));
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  if (!generated) {
    ImGui::TextDisabled("%s", tr("The file has its own normals."));
  }
  if (!m.notices.empty()) {
    ImGui::Spacing();
    ImGui::TextUnformatted(tr("Loader notices"));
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

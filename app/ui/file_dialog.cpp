#include "ui/file_dialog.hpp"
#include "ui/theme_colours.hpp"
#include "ui/translated_label.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace lightlab {

namespace fs = std::filesystem;
using i18n::tr;

namespace {
// "File" in the current language; the ID is "###lightlab-file-dialog" in every one.
std::string popupTitle() {
  return std::string(tr("File")) + "###lightlab-file-dialog";
}
}  // namespace

void FileDialog::open(Mode mode, const fs::path& start, std::vector<std::string> extensions, std::string heading) {
  m_mode = mode;
  m_heading = std::move(heading);
  m_extensions = std::move(extensions);
  m_open = true;
  m_justOpened = true;
  m_confirmReplace = false;
  m_error.clear();
  std::error_code ec;
  fs::path folder = start;
  std::string fileName;
  if (!start.empty() && !fs::is_directory(start, ec)) {
    folder = start.parent_path();
    fileName = start.filename().string();
  }
  if (folder.empty() || !fs::is_directory(folder, ec)) {
    folder = fs::current_path(ec);
  }
  enter(folder);
  m_pathText = (m_folder / fileName).string();
}

bool FileDialog::accepts(const fs::path& p) const {
  const std::string ext = p.extension().string();
  return m_extensions.empty() || std::find(m_extensions.begin(), m_extensions.end(), ext) != m_extensions.end();
}

void FileDialog::enter(const fs::path& folder) {
  std::error_code ec;
  m_folder = fs::weakly_canonical(folder, ec);
  if (ec) {
    m_folder = folder;
  }
  m_entries.clear();
  for (fs::directory_iterator it(m_folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.starts_with('.')) {
      continue;
    }
    const bool isFolder = it->is_directory(ec);
    if (isFolder || accepts(it->path())) {
      m_entries.push_back({name, isFolder});
    }
  }
  std::sort(m_entries.begin(), m_entries.end(),
            [](const Entry& a, const Entry& b) { return a.folder != b.folder ? a.folder : a.name < b.name; });
}

std::optional<fs::path> FileDialog::draw() {
  if (!m_open) {
    return std::nullopt;
  }
  const bool appearing = m_justOpened;
  if (m_justOpened) {
    ImGui::OpenPopup(popupTitle().c_str());
    m_justOpened = false;
  }
  std::optional<fs::path> chosen;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(viewport->Size.x * 0.9f, ImGui::GetFontSize() * 40.0f),
                                  std::min(viewport->Size.y * 0.85f, ImGui::GetFontSize() * 28.0f)),
                           ImGuiCond_Appearing);
  bool keepOpen = true;
  if (ImGui::BeginPopupModal(popupTitle().c_str(), &keepOpen)) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(!m_heading.empty() ? m_heading.c_str()
                           : m_mode == Mode::Open
                               ? tr("Open a scene, lesson or model (.json, a LightLab .png, .gltf, .glb)")
                               : tr("Save the scene as JSON"));
    ImGui::PopTextWrapPos();
    if (ImGui::Button(trLabel("Up"))) {
      enter(m_folder.parent_path());
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", m_folder.string().c_str());
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetTextLineHeightWithSpacing() * 2.0f;
    if (ImGui::BeginChild("entries", ImVec2(0, -footer), true)) {
      std::optional<fs::path> enterFolder;
      for (const Entry& e : m_entries) {
        const std::string label = e.folder ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
          if (e.folder) {
            enterFolder = m_folder / e.name;
          } else {
            m_pathText = (m_folder / e.name).string();
            m_confirmReplace = false;
            if (ImGui::IsMouseDoubleClicked(0)) {
              chosen = m_folder / e.name;
            }
          }
        }
      }
      if (enterFolder) {
        enter(*enterFolder);
      }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-1.0f);
    if ((appearing && m_mode == Mode::Save) || std::exchange(m_refocus, false)) {
      ImGui::SetKeyboardFocusHere();  // saving, the name is what is typed first (Enter saves)
    }
    const bool entered = ImGui::InputText("##path", &m_pathText, ImGuiInputTextFlags_EnterReturnsTrue);
    if (!m_error.empty()) {
      ImGui::TextColored(theme::colours().errorText, "%s", m_error.c_str());
    } else if (m_confirmReplace) {
      ImGui::TextColored(theme::colours().warningText, "%s",
                         tr("The file exists. Press Replace (or Enter) to overwrite it."));
    } else {
      ImGui::NewLine();
    }
    const char* okLabel =
        m_mode == Mode::Open ? trLabel("Open") : (m_confirmReplace ? trLabel("Replace") : trLabel("Save"));
    // As wide as the wider of the two labels, at least six fonts.
    const char* cancelLabel = trLabel("Cancel");
    const float buttonWidth = std::max(
        ImGui::GetFontSize() * 6.0f,
        std::max(ImGui::CalcTextSize(okLabel, nullptr, true).x, ImGui::CalcTextSize(cancelLabel, nullptr, true).x) +
            2.0f * ImGui::GetStyle().FramePadding.x);
    if (ImGui::Button(okLabel, ImVec2(buttonWidth, 0)) || entered) {
      fs::path p = m_pathText;
      std::error_code ec;
      m_error.clear();
      if (fs::is_directory(p, ec)) {
        enter(p);
        m_pathText = m_folder.string() + "/";
      } else if (m_mode == Mode::Open) {
        if (!fs::exists(p, ec)) {
          m_error = formatted(tr("No such file: %s"), p.string().c_str());
        } else {
          chosen = p;
        }
      } else {
        if (p.extension().empty()) {
          p += m_extensions.empty() ? std::string(".json") : m_extensions.front();  // page -> page.html
          m_pathText = p.string();
        }
        if (fs::exists(p, ec) && !m_confirmReplace) {
          m_confirmReplace = true;
          m_refocus = entered;  // Enter again replaces it
        } else {
          chosen = p;
        }
      }
    }
    ImGui::SameLine();
    if (ImGui::Button(cancelLabel, ImVec2(buttonWidth, 0)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      keepOpen = false;
    }
    if (chosen || !keepOpen) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (chosen || !keepOpen) {
    m_open = false;
  }
  return chosen;
}

}  // namespace lightlab

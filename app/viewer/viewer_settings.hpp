#pragma once

#include "io/atomic_file.hpp"  // writeTextAtomically, for the viewer's File ▸ Save as well
#include "lightlab/scene.hpp"
#include "ui/theme.hpp"
#include "ui/ui_state.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// What the viewer remembers between runs, besides imgui.ini and the scene.
struct ViewerSettings {
  int windowWidth = 1280;  ///< screen coordinates
  int windowHeight = 720;
  bool maximised = false;
  bool panelsVisible = true;
  std::string screenshotFolder;  ///< empty: the platform's default (ExportTarget)
  bool screenshotWithPanels = false;
  bool screenshotCustomSize = false;
  int screenshotWidth = 3840;
  int screenshotHeight = 2160;
  std::string sceneFolder;    ///< the last scene's folder: relative glTF paths resolve there
  std::string lastFile;       ///< last scene file opened or saved (for the file dialog)
  std::string sceneName;      ///< the last scene's name, shown in the title
  bool presentation = false;  ///< presentation mode (ui/presentation.hpp)
  float presentationScale = 1.5f;
  /// View ▸ Theme (ui/theme.hpp); nullopt when none was ever saved (a first
  /// start: the web page then follows the browser's prefers-contrast).
  std::optional<Theme> theme;
  /// View ▸ Language: a language's code ("es"), or empty to follow the system.
  std::string language;
  bool gltfFlatNormals = false;  ///< generated normals of glTF models: flat, else smooth
  float gltfSmoothingAngleDeg = 60.0f;
};

/// The config folder's files, and reading and writing them. Reading never
/// throws: a missing file gives defaults, a corrupt one gives defaults and a
/// notice saying why (so the viewer can show it).
class ConfigStore {
 public:
  explicit ConfigStore(std::filesystem::path folder) : m_folder(std::move(folder)) {}

  const std::filesystem::path& folder() const { return m_folder; }
  std::filesystem::path imguiIniPath() const { return m_folder / "imgui.ini"; }
  std::filesystem::path settingsPath() const { return m_folder / "viewer.json"; }
  std::filesystem::path lastScenePath() const { return m_folder / "last-scene.json"; }

  ViewerSettings loadSettings(std::vector<std::string>* notices) const;
  /// nullopt: no saved scene (first run) or an unusable one (notice added).
  std::optional<Scene> loadLastScene(std::vector<std::string>* notices) const;

  /// Written with writeTextAtomically (io/atomic_file.hpp), so a crash never
  /// leaves half a file; the folder is created first. Return an error
  /// message, or nullopt on success.
  std::optional<std::string> saveSettings(const ViewerSettings& settings) const;
  std::optional<std::string> saveLastScene(const Scene& scene) const;

 private:
  std::filesystem::path m_folder;
};

/// The settings the panels edit (panels shown, the Screenshot panel,
/// presentation mode, glTF normals), copied into the UI at start
/// (clamped to what the panels allow) and back when the state is kept.
/// One place for the field list, so a new setting cannot be read but not
/// kept.
void settingsToUi(const ViewerSettings& settings, UiState& ui);
void uiToSettings(const UiState& ui, ViewerSettings& settings);

}  // namespace lightlab

#include "viewer/viewer_settings.hpp"

#include "io/atomic_file.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"
#include "ui/presentation.hpp"
#include "ui/ui_ranges.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

// The config folder may not exist yet (a first run); a scene saved by the
// user goes only into a folder that exists.
std::optional<std::string> writeIntoFolder(const fs::path& path, const std::string& text) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    return formatted(i18n::tr("cannot create %s: %s"), path.parent_path().c_str(), ec.message().c_str());
  }
  return writeTextAtomically(path, text);
}

std::optional<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <typename T>
void readKey(const nlohmann::json& j, const char* key, T& out) {
  if (auto it = j.find(key); it != j.end()) {
    out = it->get<T>();
  }
}

// "theme": "dark" | "projector" | "high-contrast". A file from before themes
// has "high_contrast" instead, which applied only in presentation mode (and
// was true unless unticked): one that was presenting in high contrast starts
// in the high-contrast theme, so the room sees what it saw; any other has no
// theme saved (Dark, or on the web the browser's prefers-contrast). An
// unknown word is dropped with a notice, and the rest of the file kept.
std::optional<Theme> readTheme(const nlohmann::json& j, const fs::path& file, std::vector<std::string>* notices) {
  if (auto it = j.find("theme"); it != j.end()) {
    const auto word = it->get<std::string>();
    if (auto t = theme::fromKey(word)) {
      return t;
    }
    // TRANSLATORS: the words in quotes are what the settings file may hold (they stay as they are); Dark is the
    // theme's name in View ▸ Theme.
    notices->push_back(formatted(
        i18n::tr(R"(Ignored the saved theme "%s" (%s): expected "dark", "projector" or "high-contrast"; using Dark)"),
        word.c_str(), file.c_str()));
    return Theme::Dark;
  }
  bool presenting = false;
  bool highContrast = true;
  readKey(j, "presentation", presenting);
  readKey(j, "high_contrast", highContrast);
  if (presenting && highContrast) {
    return Theme::HighContrast;
  }
  return std::nullopt;
}

}  // namespace

ViewerSettings ConfigStore::loadSettings(std::vector<std::string>* notices) const {
  ViewerSettings s;
  const auto text = readText(settingsPath());
  if (!text) {
    return s;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    if (!j.is_object()) {
      throw std::runtime_error(i18n::tr("not a JSON object"));
    }
    ViewerSettings r;
    readKey(j, "window_width", r.windowWidth);
    readKey(j, "window_height", r.windowHeight);
    readKey(j, "maximised", r.maximised);
    readKey(j, "panels_visible", r.panelsVisible);
    readKey(j, "screenshot_folder", r.screenshotFolder);
    readKey(j, "screenshot_with_panels", r.screenshotWithPanels);
    readKey(j, "screenshot_custom_size", r.screenshotCustomSize);
    readKey(j, "screenshot_width", r.screenshotWidth);
    readKey(j, "screenshot_height", r.screenshotHeight);
    readKey(j, "scene_folder", r.sceneFolder);
    readKey(j, "last_file", r.lastFile);
    readKey(j, "scene_name", r.sceneName);
    readKey(j, "presentation", r.presentation);
    readKey(j, "language", r.language);
    readKey(j, "presentation_scale", r.presentationScale);
    r.theme = readTheme(j, settingsPath(), notices);
    readKey(j, "gltf_flat_normals", r.gltfFlatNormals);
    readKey(j, "gltf_smoothing_angle_deg", r.gltfSmoothingAngleDeg);
    if (!(r.presentationScale >= 1.0f && r.presentationScale <= 4.0f)) {
      // TRANSLATORS: %s is a key of viewer.json (it stays as it is).
      throw std::runtime_error(formatted(i18n::tr("%s out of range"), "presentation_scale"));
    }
    if (!(r.gltfSmoothingAngleDeg >= 0.0f && r.gltfSmoothingAngleDeg <= 180.0f)) {
      throw std::runtime_error(formatted(i18n::tr("%s out of range"), "gltf_smoothing_angle_deg"));
    }
    if (r.windowWidth < 1 || r.windowHeight < 1 || r.windowWidth > 100000 || r.windowHeight > 100000) {
      throw std::runtime_error(i18n::tr("window size out of range"));
    }
    s = r;
  } catch (const std::exception& e) {
    notices->push_back(
        formatted(i18n::tr("Ignored the saved viewer settings (%s): %s"), settingsPath().c_str(), e.what()));
  }
  return s;
}

std::optional<Scene> ConfigStore::loadLastScene(std::vector<std::string>* notices) const {
  const auto text = readText(lastScenePath());
  if (!text) {
    return std::nullopt;
  }
  SceneParseResult parsed = parseScene(*text, lastScenePath().string());
  if (!parsed.ok()) {
    notices->push_back(
        formatted(i18n::tr("Ignored the last scene, which does not load:\n%s"), parsed.describe().c_str()));
    return std::nullopt;
  }
  return std::move(parsed.scene);
}

std::optional<std::string> ConfigStore::saveSettings(const ViewerSettings& s) const {
  nlohmann::json j = {
      {"window_width", s.windowWidth},
      {"window_height", s.windowHeight},
      {"maximised", s.maximised},
      {"panels_visible", s.panelsVisible},
      {"screenshot_folder", s.screenshotFolder},
      {"screenshot_with_panels", s.screenshotWithPanels},
      {"screenshot_custom_size", s.screenshotCustomSize},
      {"screenshot_width", s.screenshotWidth},
      {"screenshot_height", s.screenshotHeight},
      {"scene_folder", s.sceneFolder},
      {"last_file", s.lastFile},
      {"scene_name", s.sceneName},
      {"presentation", s.presentation},
      {"presentation_scale", s.presentationScale},
      {"theme", std::string(theme::key(s.theme.value_or(Theme::Dark)))},
      {"language", s.language},
      {"gltf_flat_normals", s.gltfFlatNormals},
      {"gltf_smoothing_angle_deg", s.gltfSmoothingAngleDeg},
  };
  return writeIntoFolder(settingsPath(), j.dump(2) + "\n");
}

std::optional<std::string> ConfigStore::saveLastScene(const Scene& scene) const {
  return writeIntoFolder(lastScenePath(), sceneToJson(scene));
}

void settingsToUi(const ViewerSettings& settings, UiState& ui) {
  ui.panelsVisible = settings.panelsVisible;
  ui.screenshot.folder = settings.screenshotFolder;
  ui.screenshot.withPanels = settings.screenshotWithPanels;
  ui.screenshot.customSize = settings.screenshotCustomSize;
  ui.screenshot.width = std::clamp(settings.screenshotWidth, 1, ui_ranges::kMaxScreenshotWidth);
  ui.screenshot.height = std::clamp(settings.screenshotHeight, 1, ui_ranges::kMaxScreenshotHeight);
  ui.presentation.on = settings.presentation;
  ui.presentation.scale = presentation::nearestScale(settings.presentationScale);
  ui.theme = settings.theme.value_or(Theme::Dark);
  ui.language = settings.language;
  ui.model.flatNormals = settings.gltfFlatNormals;
  ui.model.smoothingAngleDeg = settings.gltfSmoothingAngleDeg;
}

void uiToSettings(const UiState& ui, ViewerSettings& settings) {
  settings.panelsVisible = ui.panelsVisible;
  settings.screenshotFolder = ui.screenshot.folder;
  settings.screenshotWithPanels = ui.screenshot.withPanels;
  settings.screenshotCustomSize = ui.screenshot.customSize;
  settings.screenshotWidth = ui.screenshot.width;
  settings.screenshotHeight = ui.screenshot.height;
  settings.sceneName = ui.sceneName;
  settings.presentation = ui.presentation.on;
  settings.presentationScale = ui.presentation.scale;
  settings.theme = ui.theme;
  settings.language = ui.language;
  settings.gltfFlatNormals = ui.model.flatNormals;
  settings.gltfSmoothingAngleDeg = ui.model.smoothingAngleDeg;
}

}  // namespace lightlab

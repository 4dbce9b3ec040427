#include "viewer/scene_document.hpp"

#include "io/atomic_file.hpp"
#include "scene_input.hpp"
#include "viewer/model_open.hpp"
#include "viewer/viewer_settings.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"

#include <algorithm>

namespace lightlab {

namespace fs = std::filesystem;

std::optional<SceneDocument::Opened> SceneDocument::read(const std::string& input, std::string* error) {
  if (input.starts_with(kBuiltinPrefix)) {
    if (auto b = builtin(std::string_view(input).substr(kBuiltinPrefix.size()))) {
      return b;
    }
  }
  const SceneParseResult parsed = loadSceneInput(input);
  if (!parsed.ok()) {
    *error = parsed.describe();
    return std::nullopt;
  }
  std::error_code ec;
  Opened o;
  o.scene = *parsed.scene;
  o.base = fs::absolute(fs::path(input), ec).parent_path();
  o.name = fs::path(input).filename().string();
  return o;
}

std::optional<SceneDocument::Opened> SceneDocument::builtin(std::string_view id) {
  for (const BuiltinScene& b : builtinScenes()) {
    if (b.id == id) {
      std::error_code ec;
      // Named as the Scenes menu names it, in the current language.
      return Opened{b.scene, fs::current_path(ec), i18n::tr(std::string(b.title).c_str()), true};
    }
  }
  return std::nullopt;
}

void SceneDocument::replace(const Scene& s, const fs::path& base, double now) {
  scene = absoluteGltfPaths(s, base);
  m_opened = scene;
  m_base = base;
  m_history.clear();
  ++m_generation;
  m_changedAt = now;
}

std::optional<std::string> SceneDocument::saveAs(const fs::path& path) const {
  std::error_code ec;
  const fs::path folder = fs::absolute(path, ec).parent_path();
  return writeTextAtomically(path, sceneToJson(gltfPathsForFolder(scene, folder)));
}

double SceneDocument::secondsToAutosave(double now) const {
  return m_changedAt < 0.0 ? -1.0 : std::max(0.0, m_changedAt + kAutosaveDelaySeconds - now);
}

bool SceneDocument::autosave(const ConfigStore& config, double now, bool force, std::string* error) {
  if (!force && (m_changedAt < 0.0 || now - m_changedAt < kAutosaveDelaySeconds)) {
    return false;
  }
  m_changedAt = -1.0;
  if (auto problem = config.saveLastScene(scene)) {
    *error = *problem;
  }
  return true;
}

}  // namespace lightlab

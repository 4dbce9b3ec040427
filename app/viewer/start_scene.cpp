#include "viewer/start_scene.hpp"

#include "viewer/viewer_settings.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/lesson.hpp"
#include "lightlab/scene_json.hpp"

#include <filesystem>
#include <iostream>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

fs::path currentFolder() {
  std::error_code ec;
  return fs::current_path(ec);
}

}  // namespace

StartText readStartText(const ViewerOptions& options) {
  const std::string& origin = options.sceneTextOrigin;
  const std::string opensDefault = "The " + origin + " holds no valid scene; the default scene is open:\n";
  if (!options.sceneTextProblem.empty()) {
    std::cerr << "lightlab: " << origin << ": " << options.sceneTextProblem << "\n";
    return StartText{std::nullopt, std::nullopt, opensDefault + options.sceneTextProblem};
  }
  if (options.sceneText.empty()) {
    return {};
  }
  if (looksLikeLesson(options.sceneText)) {
    LessonParseResult lesson = parseLesson(options.sceneText, origin, currentFolder());
    if (!lesson.ok()) {
      for (const SceneError& e : lesson.errors) {
        std::cerr << "lightlab: " << e.describe() << "\n";
      }
      const std::string why =
          "The " + origin + " holds no valid lesson; the default scene is open:\n" + lesson.describe();
      return StartText{std::nullopt, std::move(lesson), why};
    }
    return StartText{std::nullopt, std::move(lesson), std::nullopt};
  }
  const SceneParseResult parsed = parseScene(options.sceneText, origin);
  if (!parsed.ok()) {
    for (const SceneError& e : parsed.errors) {
      std::cerr << "lightlab: " << e.describe() << "\n";
    }
    return StartText{std::nullopt, std::nullopt, opensDefault + parsed.describe()};
  }
  return StartText{SceneDocument::Opened{*parsed.scene, currentFolder(), origin, false}, std::nullopt, std::nullopt};
}

std::optional<SceneDocument::Opened> lastSessionScene(const ConfigStore& config, const ViewerSettings& settings,
                                                      std::vector<std::string>* problems) {
  auto last = config.loadLastScene(problems);
  if (!last) {
    return std::nullopt;
  }
  return SceneDocument::Opened{*last, settings.sceneFolder.empty() ? currentFolder() : fs::path(settings.sceneFolder),
                               settings.sceneName.empty() ? "last session" : settings.sceneName, false};
}

SceneDocument::Opened defaultStartScene() {
  return SceneDocument::Opened{defaultScene(), currentFolder(), std::string(builtinScenes().front().title), true};
}

}  // namespace lightlab

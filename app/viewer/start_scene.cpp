#include "viewer/start_scene.hpp"

#include "viewer/viewer_settings.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/lesson.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"

#include <filesystem>
#include <iostream>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

fs::path currentFolder() {
  std::error_code ec;
  return fs::current_path(ec);
}

// Why the default scene is open instead of the start text's: the page's
// scene link (the usual origin, ViewerOptions' default) in a sentence of its
// own, any other origin by its name. `why` is the reader's (key paths, English).
std::string opensDefault(const std::string& origin, bool lesson, const std::string& why) {
  using i18n::tr;
  if (origin == "scene link") {
    return formatted(lesson ? tr("The scene link holds no valid lesson; the default scene is open:\n%s")
                            : tr("The scene link holds no valid scene; the default scene is open:\n%s"),
                     why.c_str());
  }
  // TRANSLATORS: %s names where the text came from; then the reader's problems.
  return formatted(lesson ? tr("The %s holds no valid lesson; the default scene is open:\n%s")
                          : tr("The %s holds no valid scene; the default scene is open:\n%s"),
                   origin.c_str(), why.c_str());
}

}  // namespace

StartText readStartText(const ViewerOptions& options) {
  const std::string& origin = options.sceneTextOrigin;
  if (!options.sceneTextProblem.empty()) {
    std::cerr << "lightlab: " << origin << ": " << options.sceneTextProblem << "\n";
    return StartText{std::nullopt, std::nullopt, opensDefault(origin, false, options.sceneTextProblem)};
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
      const std::string why = opensDefault(origin, true, lesson.describe());
      return StartText{std::nullopt, std::move(lesson), why};
    }
    return StartText{std::nullopt, std::move(lesson), std::nullopt};
  }
  const SceneParseResult parsed = parseScene(options.sceneText, origin);
  if (!parsed.ok()) {
    for (const SceneError& e : parsed.errors) {
      std::cerr << "lightlab: " << e.describe() << "\n";
    }
    return StartText{std::nullopt, std::nullopt, opensDefault(origin, false, parsed.describe())};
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
                               settings.sceneName.empty() ? std::string(i18n::tr("last session")) : settings.sceneName,
                               false};
}

SceneDocument::Opened defaultStartScene() {
  return SceneDocument::Opened{defaultScene(), currentFolder(),
                               i18n::tr(std::string(builtinScenes().front().title).c_str()), true};
}

}  // namespace lightlab

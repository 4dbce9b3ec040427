#pragma once

#include "viewer/scene_document.hpp"
#include "viewer/viewer_app.hpp"

#include "lightlab/lesson.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

class ConfigStore;
struct ViewerSettings;

// The viewer's first scene comes from, in this order: scene text given at
// start (the web page's #scene= link), the file named on the command line,
// the last session's scene, the default scene. A broken scene text opens
// the default scene, not the last one: the user asked for something else,
// and is told why.

/// ViewerOptions::sceneText, read.
struct StartText {
  std::optional<SceneDocument::Opened> scene;
  /// The text was a lesson (a lesson link): read, or its errors (then
  /// `problem` says so too).
  std::optional<LessonParseResult> lesson;
  /// There was text (or a link that could not be read) but no valid scene:
  /// the message for the window. Each error is also written to stderr.
  std::optional<std::string> problem;
};
StartText readStartText(const ViewerOptions& options);

/// The scene the last session kept; nullopt when there is none, with
/// `problems` saying why one that was there could not be read.
std::optional<SceneDocument::Opened> lastSessionScene(const ConfigStore& config, const ViewerSettings& settings,
                                                      std::vector<std::string>* problems);

/// The first built-in scene, as a fresh start opens it.
SceneDocument::Opened defaultStartScene();

}  // namespace lightlab

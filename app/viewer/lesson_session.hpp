#pragma once

#include "ui/commands.hpp"
#include "viewer/lesson_player.hpp"

#include "lightlab/lesson.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace lightlab {

class Notices;
class SceneDocument;
class Window;
struct Platform;
struct UiState;
struct ViewerSettings;

/// The open lesson in the viewer: opening one, showing a step (its scene
/// becomes the document, its tools the Teach state), the lesson's commands
/// (stepping, adding, updating, moving, deleting, saving, closing), and what
/// the lesson's bar and notes show. The LessonPlayer keeps the steps; this
/// ties them to the viewer's parts, which are lent for each call.
class LessonSession {
 public:
  /// The parts of the viewer a lesson changes.
  struct Viewer {
    SceneDocument& doc;
    UiState& ui;
    Notices& notices;
    Window& window;
    Platform& platform;
    ViewerSettings& settings;
    double now;
  };

  /// Opens what `read` holds, or says why not. `input` names it in
  /// messages; it is the lesson's file when `fromFile` (not a built-in or
  /// a link), which Save then suggests.
  bool open(const Viewer& v, const std::string& input, LessonParseResult read, bool fromFile);
  bool active() const { return m_player.active(); }
  void close() { m_player.close(); }
  const LessonPlayer& player() const { return m_player; }
  /// The step on screen's challenge, when it is a challenge step (else null).
  const Challenge* challenge() const {
    return m_player.active() && m_player.step().challenge ? &*m_player.step().challenge : nullptr;
  }

  /// The step as the lesson has it: its scene and its Teach tools. What the
  /// lecturer changed during the previous visit is gone.
  void show(const Viewer& v, std::size_t index);
  /// Carries out a lesson command; false for one that is not a lesson's.
  bool run(const Viewer& v, Command command);
  /// The Save dialog that is open is the lesson's (SaveLesson asked for it).
  bool savePending() const { return m_saving; }
  void forgetSave() { m_saving = false; }
  void save(const Viewer& v, const std::filesystem::path& path);

  /// Fills the lesson's bar and notes (UiState::lesson) for this frame.
  void fillUi(const Viewer& v) const;
  /// The step's title or notes were typed in the notes panel.
  void textEdited(const UiState& ui);

  /// The lesson as JSON for a link: steps that name scene files carry them
  /// inline (the page that opens the link has no files).
  std::string linkJson() const;
  /// What the next start calls the scene it reopens (the step's, without
  /// its lesson).
  std::string nameForNextStart() const;

 private:
  void showName(const Viewer& v);
  LessonStep currentAsStep(const Viewer& v) const;

  LessonPlayer m_player;
  bool m_saving = false;
};

}  // namespace lightlab

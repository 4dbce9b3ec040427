#include "viewer/lesson_session.hpp"

#include "platform/platform.hpp"
#include "ui/notices.hpp"
#include "ui/panels.hpp"
#include "ui/ui_state.hpp"
#include "viewer/lesson_tools.hpp"
#include "viewer/scene_document.hpp"
#include "viewer/viewer_settings.hpp"
#include "window/window.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

namespace lightlab {

namespace fs = std::filesystem;
using i18n::tr;

bool LessonSession::open(const Viewer& v, const std::string& input, LessonParseResult read, bool fromFile) {
  if (!read.ok()) {
    v.notices.error(formatted(tr("Could not open the lesson %s:\n%s"), input.c_str(), read.describe().c_str()), v.now);
    return false;
  }
  m_player.open(std::move(*read.lesson), fromFile ? fs::path(input) : fs::path());
  if (fromFile) {
    std::error_code ec;
    v.settings.lastFile = fs::absolute(fs::path(input), ec).string();
  }
  v.ui.lesson.showNotes = !v.ui.presentation.on;
  v.ui.lesson.editing = false;
  show(v, 0);
  // A challenge opened alone is a lesson of one step: nothing to step through.
  const std::size_t count = m_player.lesson().steps.size();
  v.notices.info(count == 1 ? formatted(tr("Opened %s"), input.c_str())
                            : formatted(i18n::trn("Opened the lesson %s: %zu step (Page Down, → or Space: next; Page "
                                                  "Up, ← or Backspace: back)",
                                                  "Opened the lesson %s: %zu steps (Page Down, → or Space: next; Page "
                                                  "Up, ← or Backspace: back)",
                                                  static_cast<long>(count)),
                                        input.c_str(), count),
                 v.now);
  return true;
}

void LessonSession::show(const Viewer& v, std::size_t index) {
  m_player.setCurrent(index);
  const LessonStep& step = m_player.step();
  v.doc.replace(step.scene, m_player.folder(), v.now);
  resetSceneUiState(v.ui);
  applyLessonTools(step.tools, v.ui.teach);
  showName(v);
}

void LessonSession::showName(const Viewer& v) {
  const Lesson& lesson = m_player.lesson();
  const std::string title = lesson.title.empty() ? std::string(tr("Lesson")) : shownText(lesson.title);
  v.ui.sceneName =
      title + " (" + std::to_string(m_player.current() + 1) + "/" + std::to_string(lesson.steps.size()) + ")";
  v.window.setTitle("LightLab - " + v.ui.sceneName);
}

// What is on screen now, as a step (inline: it may come from anywhere).
LessonStep LessonSession::currentAsStep(const Viewer& v) const {
  LessonStep s;
  s.title = tr("New step");
  s.scene = v.doc.scene;
  s.tools = lessonToolsOf(v.ui.teach);
  return s;
}

bool LessonSession::run(const Viewer& v, Command c) {
  if (!commandInfo(c).lessonOnly) {
    return false;
  }
  if (!m_player.active()) {
    return true;
  }
  if (auto to = m_player.stepFor(c)) {
    show(v, *to);
    return true;
  }
  switch (c) {
    case Command::ToggleNotes: v.ui.lesson.showNotes = !v.ui.lesson.showNotes; break;
    case Command::AddStep:
      m_player.insertAfterCurrent(currentAsStep(v));
      v.ui.lesson.editing = true;  // a new step wants its title
      v.ui.lesson.showNotes = true;
      showName(v);
      break;
    case Command::UpdateStep: m_player.updateCurrent(currentAsStep(v)); break;
    case Command::MoveStepUp:
    case Command::MoveStepDown:
      m_player.moveCurrent(c == Command::MoveStepUp ? -1 : +1);
      showName(v);
      break;
    case Command::DeleteStep:
      m_player.deleteCurrent();
      show(v, m_player.current());
      break;
    case Command::SaveLesson:
      m_saving = true;
      v.platform.files->beginSave(m_player.file().empty() ? fs::path("lesson.json") : m_player.file(), {".json"},
                                  tr("Save the lesson as JSON (docs/lesson-format.md)"));
      break;
    case Command::CloseLesson:
      m_player.close();
      v.ui.sceneName = "scene";
      v.window.setTitle("LightLab - " + v.ui.sceneName);
      break;
    default: break;
  }
  return true;
}

void LessonSession::save(const Viewer& v, const fs::path& path) {
  m_saving = false;
  if (auto problem = m_player.saveAs(path)) {
    v.notices.error(formatted(tr("Lesson not saved: %s"), problem->c_str()), v.now);
    return;
  }
  std::error_code ec;
  v.settings.lastFile = fs::absolute(path, ec).string();
  v.notices.info(formatted(tr("Lesson saved: %s"), v.platform.exports->deliver(path).c_str()), v.now);
}

void LessonSession::fillUi(const Viewer& v) const {
  LessonUi& l = v.ui.lesson;
  l.open = m_player.active();
  if (!l.open) {
    l.editing = false;
    return;
  }
  const Lesson& lesson = m_player.lesson();
  l.title = lesson.title;
  l.stepTitles.clear();
  for (const LessonStep& s : lesson.steps) {
    l.stepTitles.push_back(s.title);
  }
  l.current = m_player.current();
  l.stepTitle = m_player.step().title;
  l.notes = m_player.step().notes;
  l.edited = m_player.edited();
  // An exercise step shows its exercise's scenes, not a scene of its own:
  // the exercise panel picks them, and there is nothing to put back.
  l.stepChanged = m_player.step().kind != "exercise" &&
                  (v.doc.scene != m_player.step().scene || lessonToolsOf(v.ui.teach) != m_player.step().tools);
}

void LessonSession::textEdited(const UiState& ui) {
  m_player.setCurrentText(ui.lesson.stepTitle, ui.lesson.notes);
}

std::string LessonSession::linkJson() const {
  Lesson carried = m_player.lesson();
  for (LessonStep& s : carried.steps) {
    if (!s.sceneRef.empty() && !s.sceneRef.starts_with("builtin:")) {
      s.sceneRef.clear();
    }
  }
  return lessonToJson(carried, JsonLayout::Compact);
}

std::string LessonSession::nameForNextStart() const {
  const std::string& title = m_player.lesson().title;
  return m_player.step().title + " (" + (title.empty() ? std::string(tr("lesson")) : title) + ")";
}

}  // namespace lightlab

#pragma once

#include "ui/commands.hpp"

#include "lightlab/lesson.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

/// The lesson being presented: its steps, the one on screen, where the
/// clicker's keys go next, and the edits that make a new lesson (add the
/// current state as a step, update, move, delete, save). Showing a step is
/// the viewer's (it sets the scene and the tools from step()).
class LessonPlayer {
 public:
  /// The lesson `input` names, read; nullopt when it names none (a scene,
  /// a model, a PNG): builtin:ID of a built-in lesson, or a .json file whose
  /// top level has a "steps" array.
  static std::optional<LessonParseResult> read(const std::string& input);

  /// `file`: where it was read from (empty for a built-in); its folder
  /// resolves the steps' scene files, and Save suggests it.
  void open(Lesson lesson, std::filesystem::path file);
  void close() { m_lesson.reset(); }
  bool active() const { return m_lesson.has_value(); }

  const Lesson& lesson() const { return *m_lesson; }
  std::size_t current() const { return m_current; }
  const LessonStep& step() const { return m_lesson->steps[m_current]; }
  const std::filesystem::path& file() const { return m_file; }
  std::filesystem::path folder() const;
  /// Steps were added, changed, moved or deleted since it was opened or saved.
  bool edited() const { return m_edited; }

  /// The step `command` goes to (next, previous, first, last); nullopt
  /// for any other command, or past either end.
  std::optional<std::size_t> stepFor(Command command) const;
  /// Makes step `index` the current one (clamped to the steps).
  void setCurrent(std::size_t index);

  /// `step` after the current one, which it becomes.
  void insertAfterCurrent(LessonStep step);
  /// The current step's scene and tools become `step`'s (title and notes stay).
  void updateCurrent(const LessonStep& step);
  void setCurrentText(std::string title, std::string notes);
  /// Moves the current step one place earlier (-1) or later (+1); it stays current.
  void moveCurrent(int by);
  /// Deletes the current step unless it is the only one; the next (else the
  /// previous) becomes current.
  void deleteCurrent();

  /// Writes the lesson as JSON at `path` (atomically); steps' scene files
  /// are named relative to its folder. An error naming the file, or nullopt.
  std::optional<std::string> saveAs(const std::filesystem::path& path);

 private:
  std::optional<Lesson> m_lesson;
  std::filesystem::path m_file;
  std::size_t m_current = 0;
  bool m_edited = false;
};

}  // namespace lightlab

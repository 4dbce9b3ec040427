#pragma once

// What the lesson's bar and notes show (ui/lesson_panel.hpp): plain data
// the viewer fills in from its LessonPlayer each frame. The step's title and
// notes are edited here in place; UiActions::lessonTextEdited says when.

#include <cstddef>
#include <string>
#include <vector>

namespace lightlab {

struct LessonUi {
  bool open = false;  ///< a lesson is open
  std::string title;
  std::vector<std::string> stepTitles;
  std::size_t current = 0;
  std::string stepTitle;  ///< the current step's, editable
  std::string notes;      ///< the current step's, editable
  bool showNotes = true;
  bool editing = false;      ///< the title and notes are shown as text fields
  bool edited = false;       ///< steps added, changed, moved or deleted since the lesson was opened or saved
  bool stepChanged = false;  ///< the scene or tools on screen are not the step as written
};

}  // namespace lightlab

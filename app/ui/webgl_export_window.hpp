#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lightlab {

struct UiActions;

/// File ▸ Export as WebGL page…'s choices, before the file is chosen: the
/// scene as a page, or as an assignment starter (`lightlab export-webgl
/// --starter`), the exercise's function left for the student with a check
/// of it. Plain data: the viewer fills `exercises` when it opens the window
/// and makes the page (viewer/webgl_export.hpp).
struct WebglExportUi {
  /// An exercise a starter can be made of.
  struct Exercise {
    std::string input;  ///< builtin:exercise-ID, or the open exercise's file
    std::string title;  ///< as the list shows it
  };
  bool open = false;
  bool starter = false;             ///< the "Assignment starter" check box
  int exercise = 0;                 ///< into `exercises`
  std::vector<Exercise> exercises;  ///< the open exercise first, then the built-ins
  int framesOpen = 0;               ///< frames drawn since it opened (it centres itself on the first)
  /// The exercise a starter is made of, or null for a plain page.
  const Exercise* chosenStarter() const;
};

/// The window (when ui.open). Export… sets actions.exportWebglPage (the
/// viewer then asks where, or downloads in a browser); Cancel closes it.
void webglExportWindow(WebglExportUi& ui, UiActions& actions);

}  // namespace lightlab

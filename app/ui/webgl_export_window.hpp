#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lightlab {

struct UiActions;

/// File ▸ Export as WebGL page…'s choices, before the file is chosen: the
/// scene as a page, or as an assignment starter (`lightlab export-webgl
/// --starter`), the exercise's function left for the student with a check
/// of it. Plain data: the viewer fills the list of exercises when it opens
/// the window (and again when the language changes) and makes the page
/// (viewer/webgl_export.hpp).
struct WebglExportUi {
  bool open = false;
  bool starter = false;  ///< the "Assignment starter" check box
  int exercise = 0;      ///< into the lists below
  /// The exercises a starter can be made of, the open one first, then the
  /// built-ins: what each is read from (builtin:exercise-ID, or the open
  /// exercise's file), and its title as the list shows it.
  std::vector<std::string> exerciseInputs;
  std::vector<std::string> exerciseTitles;
  int titlesLanguage = -1;  ///< i18n::languageGeneration() the titles are in
  int framesOpen = 0;       ///< frames drawn since it opened (it centres itself on the first)
  /// The input of the exercise a starter is made of, or null for a plain page.
  const std::string* chosenStarter() const;
};

/// The window (when ui.open). Export… sets actions.exportWebglPage (the
/// viewer then asks where, or downloads in a browser); Cancel closes it.
void webglExportWindow(WebglExportUi& ui, UiActions& actions);

}  // namespace lightlab

#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace lightlab {

class AnimationExport;
class ExerciseGrading;

class Window;

struct ViewerOptions {
  std::string sceneFile;   ///< scene (.json), LightLab PNG or builtin:ID to open; empty: last scene or the default
  std::string scriptFile;  ///< --script: commands to run once the window is up (see viewer/script.hpp)
  /// A scene given as JSON text (the web page's #scene= link), opened in
  /// place of sceneFile; `sceneTextOrigin` names it in messages. When it is
  /// invalid, its errors are shown (and written to stderr, one a line) and
  /// the default scene opens.
  std::string sceneText;
  std::string sceneTextOrigin = "scene link";
  /// Why the scene text could not even be read (a link that is not
  /// base64url): shown and written to stderr like its errors; the default opens.
  std::string sceneTextProblem;
  /// Only the 3D view, no menus or panels (the web page's ?ui=0, for an
  /// iframe in slides); orbiting and zooming still work. Settings are not saved.
  bool embed = false;
};

/// The interactive lighting explorer: a window, the panels, the 3D view.
/// init() opens everything, update() runs one turn of the loop (sleeping
/// while nothing happens), shutdown() saves the state for the next start.
class ViewerApp {
 public:
  explicit ViewerApp(ViewerOptions options);
  ~ViewerApp();
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  /// False (with a message on stderr) when no window can be opened.
  bool init();
  /// One turn: waits for input (or a timer), then draws if needed. False
  /// once the window should close.
  bool update();
  /// Keeps the settings and the scene for the next start (shutdown() does
  /// too; a web page, which is never shut down, calls it when hidden).
  void saveState();
  void shutdown();

  /// Frames drawn so far (the loop draws only when something changed).
  std::uint64_t framesDrawn() const;

  /// While `interrupted` is set, update() returns false (after a clean
  /// close); `windowToWake` receives the window so a signal can wake the loop.
  void setInterruptFlag(const std::atomic<bool>* interrupted, std::atomic<Window*>* windowToWake);
  /// File ▸ Export animation… (the desktop hands makeAnimationExport() in
  /// before init(); without one the menu leaves the item out).
  void setAnimationExport(std::unique_ptr<AnimationExport> exporter);
  /// Shader exercises' grading, handed in before init(): the desktop's
  /// makeExerciseGrading() (a process with a time limit), the web page's
  /// makeInPageExerciseGrading() (its own context, a few cases a frame).
  /// Without one an exercise opens but nothing checks or grades it.
  void setExerciseGrading(std::unique_ptr<ExerciseGrading> grading);

 private:
  struct State;
  std::unique_ptr<State> m_state;
};

/// Opens the interactive window and runs until it is closed. Returns the
/// process exit code. The desktop's loop (viewer/run_viewer.cpp); the web
/// page runs ViewerApp from the browser's animation frames (web/).
int runViewer(const ViewerOptions& options);

/// The current language's characters the UI's font draws as '?' (each
/// once, UTF-8); empty when all have glyphs. For the web page's tests.
std::string languageGlyphsMissing();

}  // namespace lightlab

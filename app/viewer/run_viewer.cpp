// The desktop's loop around ViewerApp: Ctrl+C and kill close the window as
// its close button does, and the loop sleeps in the window's event wait.
#include "gl/debug_output.hpp"
#include "viewer/animation_export.hpp"
#include "viewer/crash_report.hpp"
#include "viewer/exercise_grading.hpp"
#include "viewer/signal_watcher.hpp"
#include "viewer/viewer_app.hpp"
#include "window/window.hpp"

#include <atomic>
#include <cstdlib>
#include <iostream>

namespace lightlab {

int runViewer(const ViewerOptions& options) {
  installCrashReport();
  // Ctrl+C or kill closes the window as the close button does (state saved).
  std::atomic<bool> interrupted{false};
  std::atomic<Window*> toWake{nullptr};
  SignalWatcher signals([&] {
    interrupted.store(true);
    if (toWake.load()) {
      toWake.load()->wakeUp();
    }
  });
  ViewerApp app(options);
  app.setInterruptFlag(&interrupted, &toWake);
  app.setAnimationExport(makeAnimationExport());
  app.setExerciseGrading(makeExerciseGrading());
  if (!app.init()) {
    return 1;
  }
  while (app.update()) {
  }
  app.shutdown();
  // Tests set LIGHTLAB_FAIL_ON_GL_ERRORS so that any GL error or
  // high-severity KHR_debug message during the run fails the test.
  if (std::getenv("LIGHTLAB_FAIL_ON_GL_ERRORS") && gl::debugErrorCount() > 0) {
    std::cerr << "lightlab: " << gl::debugErrorCount() << " GL error(s) during the run\n";
    return 3;
  }
  return 0;
}

}  // namespace lightlab

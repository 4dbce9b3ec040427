#pragma once

#include <atomic>
#include <memory>
#include <string>

namespace lightlab {

class Window;

struct ViewerOptions {
  std::string sceneFile;   ///< scene (.json), LightLab PNG or builtin:ID to open; empty: last scene or the default
  std::string scriptFile;  ///< --script: commands to run once the window is up (see viewer/script.hpp)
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
  void shutdown();

  /// While `interrupted` is set, update() returns false (after a clean
  /// close); `windowToWake` receives the window so a signal can wake the loop.
  void setInterruptFlag(const std::atomic<bool>* interrupted, std::atomic<Window*>* windowToWake);

 private:
  struct State;
  std::unique_ptr<State> m_state;
};

/// Opens the interactive window and runs until it is closed. Returns the
/// process exit code.
int runViewer(const ViewerOptions& options);

}  // namespace lightlab

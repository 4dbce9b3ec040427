#pragma once

#include "window/input.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lightlab {

struct WindowSize {
  int width = 0;
  int height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

struct WindowSettings {
  std::string title = "LightLab";
  WindowSize size{1280, 720};  ///< screen coordinates, before content scaling
  bool maximised = false;
};

/// What the window reports to its owner. Each is optional.
struct WindowCallbacks {
  std::function<void(const KeyEvent&)> onKey;
  std::function<void(const std::vector<std::string>& paths)> onDrop;
  std::function<void(float scale)> onContentScale;
};

/// The viewer's window: GLFW with an OpenGL 3.3 core context, made current on
/// creation, and the Dear ImGui platform backend for it. The one place in
/// the program that includes GLFW. Main thread only, except wakeUp().
class Window {
 public:
  /// Initialises GLFW (its error callback installed first, printing to
  /// stderr) and opens the window. nullptr with `error` set when GLFW or a 3.3
  /// core context is not available (no display, old driver).
  static std::unique_ptr<Window> create(const WindowSettings& settings, WindowCallbacks callbacks, std::string* error);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool shouldClose() const;
  void requestClose();

  /// Sleeps until an event arrives, or at most `timeoutSeconds` (negative:
  /// no limit, 0: only poll). Callbacks run inside.
  void waitEvents(double timeoutSeconds);
  /// Counts every input and window event so far, so the loop knows whether
  /// anything happened while it slept.
  std::uint64_t eventCount() const;
  /// Makes waitEvents return soon. Safe from any thread.
  void wakeUp();

  WindowSize framebufferSize() const;  ///< pixels; empty while minimised
  WindowSize windowSize() const;       ///< screen coordinates
  /// The window size to remember: the windowed size even while full screen.
  WindowSize restorableSize() const;
  bool maximised() const;
  float contentScale() const;  ///< the monitor's scale (1 on a plain display, 2 on HiDPI)
  double timeSeconds() const;

  bool fullScreen() const;
  void setFullScreen(bool on);
  void setTitle(const std::string& title);

  void swapBuffers();

  /// The Dear ImGui platform backend (ImGui_ImplGlfw) for this window. The
  /// ImGui context must exist before initImGui and outlive shutdownImGui.
  bool initImGui();
  void newImGuiFrame();
  void shutdownImGui();

 private:
  Window();
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab

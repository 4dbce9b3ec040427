#include "window/window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <cstdio>

namespace lightlab {

namespace {

// GLFW's one error sink, installed before glfwInit. It only prints: callers
// read the same description back with glfwGetError where they report a result.
void onGlfwError(int code, const char* description) {
  std::fprintf(stderr, "lightlab: GLFW error 0x%x: %s\n", code, description ? description : "");
}

std::string lastGlfwError() {
  const char* description = nullptr;
  if (glfwGetError(&description) != GLFW_NO_ERROR && description) {
    return description;
  }
  return "unknown GLFW error";
}

Key translateKey(int key) {
  switch (key) {
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_F5: return Key::F5;
    case GLFW_KEY_F9: return Key::F9;
    case GLFW_KEY_F11: return Key::F11;
    case GLFW_KEY_F12: return Key::F12;
    case GLFW_KEY_F: return Key::F;
    case GLFW_KEY_O: return Key::O;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_Y: return Key::Y;
    case GLFW_KEY_Z: return Key::Z;
    default: return Key::Unknown;
  }
}

}  // namespace

struct Window::Impl {
  GLFWwindow* window = nullptr;
  WindowCallbacks callbacks;
  std::atomic<std::uint64_t> events{0};
  bool imguiActive = false;
  // Dear ImGui 1.86 samples key state once per frame: a press and release
  // that arrive together (xdotool, a fast typist, a loaded machine) would be
  // lost. A release of a key pressed since the last frame waits a frame.
  std::uint64_t imguiFrame = 0;
  std::vector<std::pair<int, std::uint64_t>> pressedAt;  // key, frame it was pressed in
  struct DeferredRelease {
    int key, scancode, mods;
    std::uint64_t frame;
  };
  std::vector<DeferredRelease> deferredReleases;
  // Windowed placement, restored when leaving full screen.
  int windowedX = 0, windowedY = 0, windowedWidth = 0, windowedHeight = 0;

  void forwardKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
    auto pressed = std::find_if(pressedAt.begin(), pressedAt.end(), [key](const auto& p) { return p.first == key; });
    if (action == GLFW_PRESS) {
      if (pressed == pressedAt.end()) {
        pressedAt.emplace_back(key, imguiFrame);
      } else {
        pressed->second = imguiFrame;
      }
    } else if (action == GLFW_RELEASE && pressed != pressedAt.end()) {
      const std::uint64_t frame = pressed->second;
      pressedAt.erase(pressed);
      if (frame == imguiFrame) {
        deferredReleases.push_back({key, scancode, mods, frame});
        return;
      }
    }
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  }

  // Before ImGui's NewFrame: hand over the releases whose press a previous
  // frame has seen.
  void beginImGuiFrame() {
    std::vector<DeferredRelease> later;
    for (const DeferredRelease& r : deferredReleases) {
      if (r.frame < imguiFrame) {
        ImGui_ImplGlfw_KeyCallback(window, r.key, r.scancode, GLFW_RELEASE, r.mods);
      } else {
        later.push_back(r);
      }
    }
    deferredReleases.swap(later);
    if (!deferredReleases.empty()) {
      touched();  // one more frame is needed to deliver them
    }
    ++imguiFrame;
  }

  static Impl& of(GLFWwindow* w) { return *static_cast<Impl*>(glfwGetWindowUserPointer(w)); }
  void touched() { events.fetch_add(1, std::memory_order_relaxed); }

  // Our callbacks forward to ImGui's backend by hand (install_callbacks =
  // false), so the order is ours: ImGui first, then the app.
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
    Impl& d = of(w);
    d.touched();
    if (d.imguiActive) {
      d.forwardKey(w, key, scancode, action, mods);
    }
    if (action == GLFW_RELEASE || !d.callbacks.onKey) {
      return;
    }
    KeyEvent e;
    e.key = translateKey(key);
    e.mods.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    e.mods.shift = (mods & GLFW_MOD_SHIFT) != 0;
    e.mods.alt = (mods & GLFW_MOD_ALT) != 0;
    e.repeat = action == GLFW_REPEAT;
    if (e.key != Key::Unknown) {
      d.callbacks.onKey(e);
    }
  }
  static void onChar(GLFWwindow* w, unsigned int c) {
    of(w).touched();
    if (of(w).imguiActive) {
      ImGui_ImplGlfw_CharCallback(w, c);
    }
  }
  static void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
    of(w).touched();
    if (of(w).imguiActive) {
      ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
    }
  }
  static void onScroll(GLFWwindow* w, double x, double y) {
    of(w).touched();
    if (of(w).imguiActive) {
      ImGui_ImplGlfw_ScrollCallback(w, x, y);
    }
  }
  static void onCursorEnter(GLFWwindow* w, int entered) {
    of(w).touched();
    if (of(w).imguiActive) {
      ImGui_ImplGlfw_CursorEnterCallback(w, entered);
    }
  }
  static void onFocus(GLFWwindow* w, int focused) {
    of(w).touched();
    if (of(w).imguiActive) {
      ImGui_ImplGlfw_WindowFocusCallback(w, focused);
    }
  }
  static void onCursorPos(GLFWwindow* w, double, double) { of(w).touched(); }
  static void onResize(GLFWwindow* w, int, int) { of(w).touched(); }
  static void onRefresh(GLFWwindow* w) { of(w).touched(); }
  static void onDrop(GLFWwindow* w, int count, const char** paths) {
    Impl& d = of(w);
    d.touched();
    if (!d.callbacks.onDrop) {
      return;
    }
    const std::vector<std::string> list(paths, paths + count);
    d.callbacks.onDrop(list);
  }
  static void onContentScale(GLFWwindow* w, float x, float) {
    Impl& d = of(w);
    d.touched();
    if (d.callbacks.onContentScale) {
      d.callbacks.onContentScale(x);
    }
  }
};

Window::Window() : m_impl(std::make_unique<Impl>()) {}

Window::~Window() {
  shutdownImGui();
  if (m_impl->window) {
    glfwDestroyWindow(m_impl->window);
  }
  glfwTerminate();
}

std::unique_ptr<Window> Window::create(const WindowSettings& settings, WindowCallbacks callbacks, std::string* error) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    *error = "cannot initialise GLFW (is there a display? $DISPLAY / $WAYLAND_DISPLAY): " + lastGlfwError();
    return nullptr;
  }
  std::unique_ptr<Window> result(new Window());
  Impl& d = *result->m_impl;
  d.callbacks = std::move(callbacks);

  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_MAXIMIZED, settings.maximised ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_SAMPLES, 0);  // pixels are the contract's numbers: no multisampling

  WindowSize size = settings.size;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
    // A remembered size from a larger monitor must not open off-screen.
    int x = 0, y = 0, w = 0, h = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
    if (w > 0 && h > 0) {
      size.width = std::min(size.width, w);
      size.height = std::min(size.height, h);
    }
  }
  size.width = std::max(size.width, 320);
  size.height = std::max(size.height, 240);
  d.window = glfwCreateWindow(size.width, size.height, settings.title.c_str(), nullptr, nullptr);
  if (!d.window) {
    *error = "cannot open an OpenGL 3.3 core window: " + lastGlfwError();
    return nullptr;
  }
  glfwSetWindowSizeLimits(d.window, 320, 240, GLFW_DONT_CARE, GLFW_DONT_CARE);
  glfwSetWindowUserPointer(d.window, &d);
  glfwMakeContextCurrent(d.window);
  glfwSwapInterval(1);

  glfwSetKeyCallback(d.window, Impl::onKey);
  glfwSetCharCallback(d.window, Impl::onChar);
  glfwSetMouseButtonCallback(d.window, Impl::onMouseButton);
  glfwSetScrollCallback(d.window, Impl::onScroll);
  glfwSetCursorEnterCallback(d.window, Impl::onCursorEnter);
  glfwSetCursorPosCallback(d.window, Impl::onCursorPos);
  glfwSetWindowFocusCallback(d.window, Impl::onFocus);
  glfwSetFramebufferSizeCallback(d.window, Impl::onResize);
  glfwSetWindowRefreshCallback(d.window, Impl::onRefresh);
  glfwSetDropCallback(d.window, Impl::onDrop);
  glfwSetWindowContentScaleCallback(d.window, Impl::onContentScale);
  return result;
}

bool Window::shouldClose() const {
  return glfwWindowShouldClose(m_impl->window) != 0;
}

void Window::requestClose() {
  glfwSetWindowShouldClose(m_impl->window, GLFW_TRUE);
}

void Window::waitEvents(double timeoutSeconds) {
  if (timeoutSeconds == 0.0) {
    glfwPollEvents();
  } else if (timeoutSeconds < 0.0) {
    glfwWaitEvents();
  } else {
    glfwWaitEventsTimeout(timeoutSeconds);
  }
}

std::uint64_t Window::eventCount() const {
  return m_impl->events.load(std::memory_order_relaxed);
}

void Window::wakeUp() {
  glfwPostEmptyEvent();
}

WindowSize Window::framebufferSize() const {
  WindowSize s;
  glfwGetFramebufferSize(m_impl->window, &s.width, &s.height);
  return s;
}

WindowSize Window::windowSize() const {
  WindowSize s;
  glfwGetWindowSize(m_impl->window, &s.width, &s.height);
  return s;
}

WindowSize Window::restorableSize() const {
  if (fullScreen()) {
    return {m_impl->windowedWidth, m_impl->windowedHeight};
  }
  return windowSize();
}

bool Window::maximised() const {
  return glfwGetWindowAttrib(m_impl->window, GLFW_MAXIMIZED) != 0;
}

float Window::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(m_impl->window, &x, &y);
  return x > 0.0f ? x : 1.0f;
}

double Window::timeSeconds() const {
  return glfwGetTime();
}

bool Window::fullScreen() const {
  return glfwGetWindowMonitor(m_impl->window) != nullptr;
}

void Window::setFullScreen(bool on) {
  Impl& d = *m_impl;
  if (on == fullScreen()) {
    return;
  }
  if (on) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) {
      return;
    }
    glfwGetWindowPos(d.window, &d.windowedX, &d.windowedY);
    glfwGetWindowSize(d.window, &d.windowedWidth, &d.windowedHeight);
    glfwSetWindowMonitor(d.window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(d.window, nullptr, d.windowedX, d.windowedY, std::max(d.windowedWidth, 320),
                         std::max(d.windowedHeight, 240), GLFW_DONT_CARE);
  }
  d.touched();
}

void Window::setTitle(const std::string& title) {
  glfwSetWindowTitle(m_impl->window, title.c_str());
}

void Window::swapBuffers() {
  glfwSwapBuffers(m_impl->window);
}

bool Window::initImGui() {
  if (!ImGui_ImplGlfw_InitForOpenGL(m_impl->window, false)) {
    return false;
  }
  m_impl->imguiActive = true;
  return true;
}

void Window::newImGuiFrame() {
  m_impl->beginImGuiFrame();
  ImGui_ImplGlfw_NewFrame();
}

void Window::shutdownImGui() {
  if (m_impl->imguiActive) {
    m_impl->imguiActive = false;
    ImGui_ImplGlfw_Shutdown();
  }
}

}  // namespace lightlab

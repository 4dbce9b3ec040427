// The desktop's window: Debian's GLFW with an OpenGL 3.3 core context.
#include "window/window_impl.hpp"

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

}  // namespace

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

  d.installCallbacks();
  glfwSetWindowContentScaleCallback(d.window, Impl::onContentScale);
  return result;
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

void Window::wakeUp() {
  glfwPostEmptyEvent();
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

}  // namespace lightlab

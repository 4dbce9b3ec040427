// The browser's window: the page's canvas, through Emscripten's GLFW (a
// JavaScript library) with a WebGL2 context. What Emscripten's GLFW leaves
// out is done here with the browser's own interfaces: the canvas is sized
// to fill the page at devicePixelRatio (so it is sharp on HiDPI screens; the
// UI is scaled by the same ratio through the content scale), and full screen
// is the Fullscreen API on the whole page.
//
// Window coordinates are canvas pixels here: Emscripten's GLFW reports the
// mouse in the canvas's backing-store pixels, so window and framebuffer
// size are the same and the panels' layout needs no second scale.
#include "window/window_impl.hpp"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdio>

namespace lightlab {

namespace {

// Resizes the canvas's drawing buffer without Emscripten's GLFW resize path,
// which would ask for full screen when the size equals the screen's and
// replaces the size with the screen's CSS size while in full screen; the
// canvas's CSS size stays the page's (see web/shell.html).
// clang-format off
EM_JS(void, lightlab_size_canvas, (int width, int height), {
  Browser.setCanvasSize(width, height, true);
  if (GLFW.active) {
    GLFW.active.width = width;
    GLFW.active.height = height;
  }
});
EM_JS(int, lightlab_is_full_screen, (), {
  return document.fullscreenElement ? 1 : 0;
});
EM_JS(void, lightlab_set_full_screen, (int on), {
  if (on && !document.fullscreenElement && document.documentElement.requestFullscreen) {
    document.documentElement.requestFullscreen().catch(function(e) { console.warn("LightLab: full screen refused: " + e); });
  } else if (!on && document.fullscreenElement) {
    document.exitFullscreen();
  }
});
// clang-format on

// The canvas's size on the page, in device pixels, and the ratio.
struct CanvasFit {
  int width = 0;
  int height = 0;
  float scale = 1.0f;
};

CanvasFit measureCanvas() {
  double cssWidth = 0.0, cssHeight = 0.0;
  emscripten_get_element_css_size("#canvas", &cssWidth, &cssHeight);
  const double ratio = emscripten_get_device_pixel_ratio();
  CanvasFit fit;
  fit.scale = ratio > 0.0 ? static_cast<float>(ratio) : 1.0f;
  fit.width = std::max(1, static_cast<int>(std::lround(cssWidth * fit.scale)));
  fit.height = std::max(1, static_cast<int>(std::lround(cssHeight * fit.scale)));
  return fit;
}

}  // namespace

// Resizes the canvas when the page or the ratio changed (a window resize, a
// browser zoom, a move to another screen, full screen).
bool Window::Impl::fitCanvas() {
  Impl& d = *this;
  const CanvasFit fit = measureCanvas();
  int width = 0, height = 0;
  glfwGetFramebufferSize(d.window, &width, &height);
  bool changed = false;
  if (fit.width != width || fit.height != height) {
    lightlab_size_canvas(fit.width, fit.height);
    changed = true;
  }
  if (fit.scale != d.canvasScale) {
    d.canvasScale = fit.scale;
    d.contentScaleChanged(fit.scale);
    changed = true;
  }
  if (changed) {
    d.touched();
  }
  return changed;
}

std::unique_ptr<Window> Window::create(const WindowSettings& settings, WindowCallbacks callbacks, std::string* error) {
  glfwSetErrorCallback([](int code, const char* description) {
    std::fprintf(stderr, "lightlab: GLFW error 0x%x: %s\n", code, description);
  });
  if (!glfwInit()) {
    *error = "cannot initialise the page's canvas";
    return nullptr;
  }
  std::unique_ptr<Window> result(new Window());
  Impl& d = *result->m_impl;
  d.callbacks = std::move(callbacks);

  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_ALPHA_BITS, 0);  // an opaque canvas: the page must not show through the view
  glfwWindowHint(GLFW_SAMPLES, 0);     // pixels are the contract's numbers: no multisampling
  const CanvasFit fit = measureCanvas();
  d.canvasScale = fit.scale;
  d.window = glfwCreateWindow(fit.width, fit.height, settings.title.c_str(), nullptr, nullptr);
  if (!d.window) {
    *error = "this browser gives the page no WebGL2 context (is hardware acceleration or WebGL turned off?)";
    return nullptr;
  }
  glfwSetWindowUserPointer(d.window, &d);
  glfwMakeContextCurrent(d.window);
  d.installCallbacks();
  return result;
}

void Window::waitEvents(double) {
  // The browser delivers events between animation frames and the page never
  // blocks: the loop is emscripten_set_main_loop's, one call a frame. What
  // is left is to follow the page's size.
  glfwPollEvents();
  m_impl->fitCanvas();
}

void Window::wakeUp() {
  m_impl->touched();
}

WindowSize Window::restorableSize() const {
  return windowSize();
}

bool Window::maximised() const {
  return false;
}

float Window::contentScale() const {
  return m_impl->canvasScale;
}

bool Window::fullScreen() const {
  return lightlab_is_full_screen() != 0;
}

void Window::setFullScreen(bool on) {
  lightlab_set_full_screen(on ? 1 : 0);
  m_impl->touched();
}

void Window::setTitle(const std::string& title) {
  glfwSetWindowTitle(m_impl->window, title.c_str());
}

}  // namespace lightlab

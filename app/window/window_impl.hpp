#pragma once

// The GLFW half that the desktop's and the browser's windows share (both
// are GLFW: Debian's library on the desktop, Emscripten's JavaScript one in
// the browser): the input callbacks, forwarded to Dear ImGui's backend and
// to the owner. Private to window/.

#include "window/window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <utility>
#include <vector>

namespace lightlab {

inline Key translateKey(int key) {
  switch (key) {
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_END: return Key::End;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: return Key::Plus;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
    case GLFW_KEY_F6: return Key::F6;
    case GLFW_KEY_L: return Key::L;
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_F5: return Key::F5;
    case GLFW_KEY_F9: return Key::F9;
    case GLFW_KEY_F11: return Key::F11;
    case GLFW_KEY_F12: return Key::F12;
    case GLFW_KEY_E: return Key::E;
    case GLFW_KEY_F: return Key::F;
    case GLFW_KEY_N: return Key::N;
    case GLFW_KEY_O: return Key::O;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_R: return Key::R;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_Y: return Key::Y;
    case GLFW_KEY_Z: return Key::Z;
    default: return Key::Unknown;
  }
}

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
  void contentScaleChanged(float scale) {
    touched();
    if (callbacks.onContentScale) {
      callbacks.onContentScale(scale);
    }
  }
  static void onContentScale(GLFWwindow* w, float x, float) { of(w).contentScaleChanged(x); }

  /// Installs the callbacks above on `window` (after glfwCreateWindow).
  void installCallbacks();

  // What only one platform uses.
  int windowedX = 0, windowedY = 0, windowedWidth = 0, windowedHeight = 0;  ///< desktop: restored after full screen
  float canvasScale = 1.0f;  ///< browser: devicePixelRatio the canvas was last sized for
  /// Browser: sizes the canvas to the page at devicePixelRatio; true when
  /// it changed (web_window.cpp).
  bool fitCanvas();
};

}  // namespace lightlab

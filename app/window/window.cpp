#include "window/window_impl.hpp"

namespace lightlab {

// Our callbacks forward to ImGui's backend by hand (install_callbacks =
// false), so the order is ours: ImGui first, then the app.
void Window::Impl::installCallbacks() {
  glfwSetKeyCallback(window, onKey);
  glfwSetCharCallback(window, onChar);
  glfwSetMouseButtonCallback(window, onMouseButton);
  glfwSetScrollCallback(window, onScroll);
  glfwSetCursorEnterCallback(window, onCursorEnter);
  glfwSetCursorPosCallback(window, onCursorPos);
  glfwSetWindowFocusCallback(window, onFocus);
  glfwSetFramebufferSizeCallback(window, onResize);
  glfwSetWindowRefreshCallback(window, onRefresh);
  glfwSetDropCallback(window, onDrop);
}

Window::Window() : m_impl(std::make_unique<Impl>()) {}

Window::~Window() {
  shutdownImGui();
  if (m_impl->window) {
    glfwDestroyWindow(m_impl->window);
  }
  glfwTerminate();
}

bool Window::shouldClose() const {
  return glfwWindowShouldClose(m_impl->window) != 0;
}

void Window::requestClose() {
  glfwSetWindowShouldClose(m_impl->window, GLFW_TRUE);
}

std::uint64_t Window::eventCount() const {
  return m_impl->events.load(std::memory_order_relaxed);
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

double Window::timeSeconds() const {
  return glfwGetTime();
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

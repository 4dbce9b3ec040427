#pragma once

#include <memory>
#include <string>

namespace lightlab {

/// An OpenGL 3.3+ core context with no window and no display server: EGL on
/// Mesa's surfaceless platform (EGL_MESA_platform_surfaceless). Rendering
/// goes to framebuffer objects. The second way to get a context, beside the
/// viewer's GLFW window.
class HeadlessContext {
 public:
  /// Creates and makes current; nullptr with `error` set when the platform
  /// or a 3.3 core context is not available.
  static std::unique_ptr<HeadlessContext> create(std::string* error);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// "OpenGL 4.5 (Core Profile) Mesa ..., llvmpipe ..." for logs.
  std::string description() const;

 private:
  HeadlessContext() = default;
  void* m_display = nullptr;
  void* m_context = nullptr;
};

}  // namespace lightlab

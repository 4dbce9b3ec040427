#include "headless/egl_context.hpp"

#include "gl/driver_heap.hpp"
#include "gl/gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>

namespace lightlab {

namespace {
std::string eglErrorText(EGLint code) {
  switch (code) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    default: return "EGL error " + std::to_string(code);
  }
}
}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string* error) {
  gl::keepHeapForDrawing();
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!clientExtensions || !std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    *error = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); install Mesa's libegl-mesa0";
    return nullptr;
  }
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) {
    *error = "eglGetPlatformDisplayEXT is not available";
    return nullptr;
  }
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    *error = "cannot initialise the EGL surfaceless display: " + eglErrorText(eglGetError());
    return nullptr;
  }
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
  ctx->m_display = display;

  if (!eglBindAPI(EGL_OPENGL_API)) {
    *error = "EGL cannot bind the desktop OpenGL API: " + eglErrorText(eglGetError());
    return nullptr;
  }
  // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which no surfaceless config has.
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0) {
    const EGLint anyConfig[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (!eglChooseConfig(display, anyConfig, &config, 1, &configCount) || configCount == 0) {
      *error = "no EGL config for desktop OpenGL: " + eglErrorText(eglGetError());
      return nullptr;
    }
  }
  const EGLint contextAttributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {
    *error = "cannot create an OpenGL 3.3 core context: " + eglErrorText(eglGetError());
    return nullptr;
  }
  ctx->m_context = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    *error = "cannot make the surfaceless context current: " + eglErrorText(eglGetError());
    return nullptr;
  }
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  if (m_display) {
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (m_context) {
      eglDestroyContext(m_display, m_context);
    }
    eglReleaseThread();
    // No eglTerminate: the display is process-wide (EGL hands the same one to
    // every caller), and Mesa unloads its driver on terminate, which leaves
    // driver allocations that LeakSanitizer can no longer attribute to any
    // library. The process exit reclaims the display.
  }
}

std::string HeadlessContext::description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

}  // namespace lightlab

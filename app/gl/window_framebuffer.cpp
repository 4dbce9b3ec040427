#include "gl/window_framebuffer.hpp"

namespace lightlab::gl {

void bindWindow(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
}

void clearWindow(int width, int height, float red, float green, float blue) {
  bindWindow(width, height);
  glClearColor(red, green, blue, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void copyToWindow(const Framebuffer& source, int left, int top, int windowWidth, int windowHeight) {
  const int w = source.width();
  const int h = source.height();
  const int bottom = windowHeight - top - h;  // GL's origin is bottom-left
  source.bind();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, w, h, left, bottom, left + w, bottom + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  bindWindow(windowWidth, windowHeight);
}

std::vector<std::uint8_t> readWindow(int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return readPixelsTopDown(0, 0, width, height);
}

}  // namespace lightlab::gl

#include "gl/framebuffer.hpp"

#include <cstring>
#include <utility>

namespace lightlab::gl {

Framebuffer::Framebuffer(int width, int height) : m_width(width), m_height(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    return;
  }
  glGenRenderbuffers(1, &m_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, m_colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &m_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &m_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_colour);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete || glGetError() != GL_NO_ERROR) {
    release();
  }
}

Framebuffer::~Framebuffer() {
  release();
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept
    : m_fbo(std::exchange(o.m_fbo, 0)),
      m_colour(std::exchange(o.m_colour, 0)),
      m_depth(std::exchange(o.m_depth, 0)),
      m_width(o.m_width),
      m_height(o.m_height) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
  if (this != &o) {
    release();
    m_fbo = std::exchange(o.m_fbo, 0);
    m_colour = std::exchange(o.m_colour, 0);
    m_depth = std::exchange(o.m_depth, 0);
    m_width = o.m_width;
    m_height = o.m_height;
  }
  return *this;
}

void Framebuffer::release() {
  if (m_fbo)
    glDeleteFramebuffers(1, &m_fbo);
  if (m_colour)
    glDeleteRenderbuffers(1, &m_colour);
  if (m_depth)
    glDeleteRenderbuffers(1, &m_depth);
  m_fbo = m_colour = m_depth = 0;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glViewport(0, 0, m_width, m_height);
}

std::vector<std::uint8_t> Framebuffer::readRgba() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
  auto pixels = readPixelsTopDown(0, 0, m_width, m_height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return pixels;
}

std::vector<std::uint8_t> readPixelsTopDown(int x, int y, int width, int height) {
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  // GL's rows go bottom to top; image files go top to bottom.
  std::vector<std::uint8_t> swap(row);
  for (int r = 0; r < height / 2; ++r) {
    std::uint8_t* a = pixels.data() + static_cast<std::size_t>(r) * row;
    std::uint8_t* b = pixels.data() + static_cast<std::size_t>(height - 1 - r) * row;
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
  return pixels;
}

}  // namespace lightlab::gl

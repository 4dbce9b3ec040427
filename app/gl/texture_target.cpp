#include "gl/texture_target.hpp"

#include "gl/framebuffer.hpp"

#include <utility>

namespace lightlab::gl {

TextureTarget::TextureTarget(int width, int height) : m_width(width), m_height(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    return;
  }
  glGenTextures(1, &m_texture);
  glBindTexture(GL_TEXTURE_2D, m_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Nearest: the composite samples texel centres one to one.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenRenderbuffers(1, &m_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &m_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_texture, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (!complete || glGetError() != GL_NO_ERROR) {
    release();
  }
}

TextureTarget::~TextureTarget() {
  release();
}

TextureTarget::TextureTarget(TextureTarget&& o) noexcept
    : m_fbo(std::exchange(o.m_fbo, 0)),
      m_texture(std::exchange(o.m_texture, 0)),
      m_depth(std::exchange(o.m_depth, 0)),
      m_width(o.m_width),
      m_height(o.m_height) {}

TextureTarget& TextureTarget::operator=(TextureTarget&& o) noexcept {
  if (this != &o) {
    release();
    m_fbo = std::exchange(o.m_fbo, 0);
    m_texture = std::exchange(o.m_texture, 0);
    m_depth = std::exchange(o.m_depth, 0);
    m_width = o.m_width;
    m_height = o.m_height;
  }
  return *this;
}

void TextureTarget::release() {
  if (m_fbo)
    glDeleteFramebuffers(1, &m_fbo);
  if (m_texture)
    glDeleteTextures(1, &m_texture);
  if (m_depth)
    glDeleteRenderbuffers(1, &m_depth);
  m_fbo = m_texture = m_depth = 0;
}

void TextureTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  glViewport(0, 0, m_width, m_height);
}

std::vector<std::uint8_t> TextureTarget::readRgba() const {
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
  auto pixels = readPixelsTopDown(0, 0, m_width, m_height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return pixels;
}

}  // namespace lightlab::gl

#include "gl/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace lightlab::gl {

namespace {

GLuint boundName(GLenum binding) {
  GLint name = 0;
  glGetIntegerv(binding, &name);
  return static_cast<GLuint>(name);
}

// The bindings a Framebuffer touches outside bind(), put back as they were
// when this goes out of scope (the binding rule in framebuffer.hpp).
class KeepBindings {
 public:
  KeepBindings()
      : m_draw(boundName(GL_DRAW_FRAMEBUFFER_BINDING)),
        m_read(boundName(GL_READ_FRAMEBUFFER_BINDING)),
        m_renderbuffer(boundName(GL_RENDERBUFFER_BINDING)),
        m_texture(boundName(GL_TEXTURE_BINDING_2D)) {}
  ~KeepBindings() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_draw);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_read);
    glBindRenderbuffer(GL_RENDERBUFFER, m_renderbuffer);
    glBindTexture(GL_TEXTURE_2D, m_texture);
  }
  KeepBindings(const KeepBindings&) = delete;
  KeepBindings& operator=(const KeepBindings&) = delete;

 private:
  GLuint m_draw;
  GLuint m_read;
  GLuint m_renderbuffer;
  GLuint m_texture;
};

GLuint newRenderbuffer(GLenum format, int width, int height) {
  GLuint name = 0;
  glGenRenderbuffers(1, &name);
  glBindRenderbuffer(GL_RENDERBUFFER, name);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return name;
}

GLuint newColourTexture(int width, int height) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Nearest: the composite samples texel centres one to one.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return name;
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, ColourStorage colour)
    : m_storage(colour), m_width(width), m_height(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);  // the depth buffer is a renderbuffer either way
  if (colour == ColourStorage::Texture) {
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    maxSize = std::min(maxSize, maxTexture);
  }
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    return;
  }
  const KeepBindings keep;
  m_colour =
      colour == ColourStorage::Texture ? newColourTexture(width, height) : newRenderbuffer(GL_RGBA8, width, height);
  m_depth = newRenderbuffer(GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &m_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
  if (colour == ColourStorage::Texture) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_colour, 0);
  } else {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_colour);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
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
      m_storage(o.m_storage),
      m_width(o.m_width),
      m_height(o.m_height) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
  if (this != &o) {
    release();
    m_fbo = std::exchange(o.m_fbo, 0);
    m_colour = std::exchange(o.m_colour, 0);
    m_depth = std::exchange(o.m_depth, 0);
    m_storage = o.m_storage;
    m_width = o.m_width;
    m_height = o.m_height;
  }
  return *this;
}

void Framebuffer::release() {
  if (m_fbo)
    glDeleteFramebuffers(1, &m_fbo);
  if (m_colour && m_storage == ColourStorage::Texture)
    glDeleteTextures(1, &m_colour);
  else if (m_colour)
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
  const KeepBindings keep;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
  return readPixelsTopDown(0, 0, m_width, m_height);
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

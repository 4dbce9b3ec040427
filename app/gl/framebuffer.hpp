#pragma once

#include "gl/gl.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::gl {

/// An offscreen RGBA8 colour + 24-bit depth target, for headless renders and
/// for screenshots larger than the window. Move-only.
class Framebuffer {
 public:
  Framebuffer() = default;
  /// Creates a width×height target; valid() is false if the driver refuses
  /// (size beyond GL_MAX_RENDERBUFFER_SIZE, out of memory).
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  bool valid() const { return m_fbo != 0; }
  int width() const { return m_width; }
  int height() const { return m_height; }
  void bind() const;

  /// RGBA8 rows top to bottom (as image files store them).
  std::vector<std::uint8_t> readRgba() const;

 private:
  void release();
  GLuint m_fbo = 0;
  GLuint m_colour = 0;
  GLuint m_depth = 0;
  int m_width = 0;
  int m_height = 0;
};

/// Reads the currently bound read framebuffer's region as RGBA8, top row first.
std::vector<std::uint8_t> readPixelsTopDown(int x, int y, int width, int height);

}  // namespace lightlab::gl

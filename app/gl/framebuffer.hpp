#pragma once

#include "gl/gl.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::gl {

/// What holds a Framebuffer's colour: a renderbuffer (read back or blitted:
/// headless renders, screenshots, the viewer's view), or a texture that a
/// later pass samples (the difference view composites two of them).
enum class ColourStorage { Renderbuffer, Texture };

/// An offscreen RGBA8 colour + 24-bit depth target. Move-only. Written to
/// OpenGL ES 3.0 as well as desktop GL 3.3 (the browser build uses it too).
///
/// The binding rule: only bind() changes what is bound. Creating a target
/// and readRgba() leave the draw and read framebuffers, the renderbuffer and
/// the 2D texture bound as they found them, so either may happen while
/// another target is bound (the difference view creates its images inside
/// the viewer's view target).
class Framebuffer {
 public:
  Framebuffer() = default;
  /// Creates a width×height target; valid() is false if the driver refuses
  /// (a side beyond GL_MAX_RENDERBUFFER_SIZE or, for a texture,
  /// GL_MAX_TEXTURE_SIZE; out of memory).
  Framebuffer(int width, int height, ColourStorage colour = ColourStorage::Renderbuffer);
  ~Framebuffer();
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  bool valid() const { return m_fbo != 0; }
  int width() const { return m_width; }
  int height() const { return m_height; }
  ColourStorage colourStorage() const { return m_storage; }
  /// The colour texture (ColourStorage::Texture; nearest filtering, clamped
  /// to the edge), or 0 for a renderbuffer target.
  GLuint texture() const { return m_storage == ColourStorage::Texture ? m_colour : 0; }
  /// Binds it as the draw and read framebuffer, with a viewport over all of it.
  void bind() const;

  /// RGBA8 rows top to bottom (as image files store them).
  std::vector<std::uint8_t> readRgba() const;

 private:
  void release();
  GLuint m_fbo = 0;
  GLuint m_colour = 0;  ///< a renderbuffer or a texture, as m_storage says
  GLuint m_depth = 0;
  ColourStorage m_storage = ColourStorage::Renderbuffer;
  int m_width = 0;
  int m_height = 0;
};

/// Reads the currently bound read framebuffer's region as RGBA8, top row first.
std::vector<std::uint8_t> readPixelsTopDown(int x, int y, int width, int height);

}  // namespace lightlab::gl

#pragma once

#include "gl/gl.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::gl {

/// An offscreen RGBA8 colour texture + 24-bit depth target whose colour a
/// later pass can sample (the difference view composites two of them).
/// Move-only.
class TextureTarget {
 public:
  TextureTarget() = default;
  TextureTarget(int width, int height);
  ~TextureTarget();
  TextureTarget(TextureTarget&& other) noexcept;
  TextureTarget& operator=(TextureTarget&& other) noexcept;
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  bool valid() const { return m_fbo != 0; }
  int width() const { return m_width; }
  int height() const { return m_height; }
  GLuint texture() const { return m_texture; }
  /// Binds it as the draw and read framebuffer with a full viewport.
  void bind() const;
  /// RGBA8 rows top to bottom.
  std::vector<std::uint8_t> readRgba() const;

 private:
  void release();
  GLuint m_fbo = 0;
  GLuint m_texture = 0;
  GLuint m_depth = 0;
  int m_width = 0;
  int m_height = 0;
};

}  // namespace lightlab::gl

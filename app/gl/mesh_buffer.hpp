#pragma once

#include "gl/gl.hpp"

#include "lightlab/mesh.hpp"

#include <glm/vec3.hpp>

#include <span>

namespace lightlab::gl {

/// A TriangleMesh uploaded to the GPU: interleaved position + normal at
/// attribute locations 0 and 1, 32-bit indices. Move-only.
class MeshBuffer {
 public:
  MeshBuffer() = default;
  explicit MeshBuffer(const TriangleMesh& mesh);
  /// Positions only, drawn as GL_LINES or GL_TRIANGLES (markers, arrows).
  MeshBuffer(std::span<const glm::vec3> positions, GLenum primitive);
  ~MeshBuffer();
  MeshBuffer(MeshBuffer&& other) noexcept;
  MeshBuffer& operator=(MeshBuffer&& other) noexcept;
  MeshBuffer(const MeshBuffer&) = delete;
  MeshBuffer& operator=(const MeshBuffer&) = delete;

  void draw() const;
  bool valid() const { return m_vao != 0; }

 private:
  void release();
  GLuint m_vao = 0;
  GLuint m_vertices = 0;
  GLuint m_indices = 0;
  GLsizei m_count = 0;
  GLenum m_primitive = GL_TRIANGLES;
};

}  // namespace lightlab::gl

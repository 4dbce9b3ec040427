#include "gl/mesh_buffer.hpp"

#include <utility>
#include <vector>

namespace lightlab::gl {

MeshBuffer::MeshBuffer(const TriangleMesh& mesh) {
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    const glm::vec3& n = mesh.normals[i];
    interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  glGenVertexArrays(1, &m_vao);
  glBindVertexArray(m_vao);
  glGenBuffers(1, &m_vertices);
  glBindBuffer(GL_ARRAY_BUFFER, m_vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  constexpr GLsizei kStride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  // GL takes the offset into the bound buffer as a pointer.
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(3 * sizeof(float)));  // NOLINT(performance-no-int-to-ptr)
  glGenBuffers(1, &m_indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  m_count = static_cast<GLsizei>(mesh.indices.size());
  m_primitive = GL_TRIANGLES;
}

MeshBuffer::MeshBuffer(std::span<const glm::vec3> positions, GLenum primitive) {
  glGenVertexArrays(1, &m_vao);
  glBindVertexArray(m_vao);
  glGenBuffers(1, &m_vertices);
  glBindBuffer(GL_ARRAY_BUFFER, m_vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size_bytes()), positions.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  m_count = static_cast<GLsizei>(positions.size());
  m_primitive = primitive;
}

MeshBuffer::~MeshBuffer() {
  release();
}

MeshBuffer::MeshBuffer(MeshBuffer&& o) noexcept
    : m_vao(std::exchange(o.m_vao, 0)),
      m_vertices(std::exchange(o.m_vertices, 0)),
      m_indices(std::exchange(o.m_indices, 0)),
      m_count(o.m_count),
      m_primitive(o.m_primitive) {}

MeshBuffer& MeshBuffer::operator=(MeshBuffer&& o) noexcept {
  if (this != &o) {
    release();
    m_vao = std::exchange(o.m_vao, 0);
    m_vertices = std::exchange(o.m_vertices, 0);
    m_indices = std::exchange(o.m_indices, 0);
    m_count = o.m_count;
    m_primitive = o.m_primitive;
  }
  return *this;
}

void MeshBuffer::release() {
  if (m_indices)
    glDeleteBuffers(1, &m_indices);
  if (m_vertices)
    glDeleteBuffers(1, &m_vertices);
  if (m_vao)
    glDeleteVertexArrays(1, &m_vao);
  m_vao = m_vertices = m_indices = 0;
}

void MeshBuffer::draw() const {
  if (!m_vao) {
    return;
  }
  glBindVertexArray(m_vao);
  if (m_indices) {
    glDrawElements(m_primitive, m_count, GL_UNSIGNED_INT, nullptr);
  } else {
    glDrawArrays(m_primitive, 0, m_count);
  }
  glBindVertexArray(0);
}

}  // namespace lightlab::gl

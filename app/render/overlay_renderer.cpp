#include "render/overlay_renderer.hpp"
#include "render/shader_program.hpp"

#include "gl/gl.hpp"
#include "gl/program.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace lightlab {

std::vector<glm::vec3> arrowTriangles(const OverlayArrow& arrow, const glm::vec3& eye, float halfWidth,
                                      float headLength) {
  const glm::vec3 axis = arrow.to - arrow.from;
  const float length = glm::length(axis);
  if (length <= 0.0f) {
    return {};
  }
  const glm::vec3 dir = axis / length;
  const glm::vec3 toEye = eye - 0.5f * (arrow.from + arrow.to);
  glm::vec3 side = glm::cross(dir, toEye);
  const float sideLength = glm::length(side);
  if (sideLength <= 1e-6f * std::max(1.0f, glm::length(toEye))) {
    return {};
  }
  side /= sideLength;
  const float head = std::min(headLength, 0.5f * length);
  const glm::vec3 neck = arrow.to - dir * head;
  const glm::vec3 s = side * halfWidth;
  const glm::vec3 wing = side * (3.0f * halfWidth);
  return {arrow.from - s, arrow.from + s, neck + s,   // shaft
          arrow.from - s, neck + s,       neck - s,   //
          neck - wing,    neck + wing,    arrow.to};  // head
}

struct OverlayRenderer::Impl {
  gl::Program flat;
  GLuint vao = 0;
  GLuint vbo = 0;
};

OverlayRenderer::OverlayRenderer() : m_impl(std::make_unique<Impl>()) {}

OverlayRenderer::~OverlayRenderer() {
  if (m_impl->vbo)
    glDeleteBuffers(1, &m_impl->vbo);
  if (m_impl->vao)
    glDeleteVertexArrays(1, &m_impl->vao);
}

std::unique_ptr<OverlayRenderer> OverlayRenderer::create(const ShaderFileSource& shaders, std::string* error) {
  std::unique_ptr<OverlayRenderer> r(new OverlayRenderer());
  r->m_impl->flat = buildProgram(shaders, {"flat_color.vert", "flat_color.frag", {}}, error);
  if (!r->m_impl->flat.valid()) {
    return nullptr;
  }
  glGenVertexArrays(1, &r->m_impl->vao);
  glGenBuffers(1, &r->m_impl->vbo);
  glBindVertexArray(r->m_impl->vao);
  glBindBuffer(GL_ARRAY_BUFFER, r->m_impl->vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  return r;
}

void OverlayRenderer::drawPositions(std::span<const glm::vec3> positions, unsigned int primitive) {
  if (positions.empty()) {
    return;
  }
  glBindVertexArray(m_impl->vao);
  glBindBuffer(GL_ARRAY_BUFFER, m_impl->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size_bytes()), positions.data(), GL_STREAM_DRAW);
  glDrawArrays(primitive, 0, static_cast<GLsizei>(positions.size()));
  glBindVertexArray(0);
}

void OverlayRenderer::drawLines(const glm::mat4& viewProjection, std::span<const glm::vec3> segments,
                                const glm::vec4& colour, bool depthTest) {
  if (depthTest) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  m_impl->flat.use();
  m_impl->flat.set("u_MvpMatrix", viewProjection);
  m_impl->flat.set("u_Color", colour);
  drawPositions(segments, GL_LINES);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(0);
}

void OverlayRenderer::drawArrows(const Camera& camera, Viewport viewport, std::span<const OverlayArrow> arrows,
                                 float widthPx) {
  const glm::mat4 viewProjection = projectionMatrix(camera, viewport.aspect()) * viewMatrix(camera);
  glDisable(GL_DEPTH_TEST);
  m_impl->flat.use();
  m_impl->flat.set("u_MvpMatrix", viewProjection);
  const float pixelsPerUnitAtOne =
      static_cast<float>(viewport.height) / (2.0f * std::tan(glm::radians(camera.fovyDeg) * 0.5f));
  for (const OverlayArrow& a : arrows) {
    // World size of one pixel at the arrow's start, so arrows keep their
    // on-screen width at any zoom.
    const float distance = std::max(1e-4f, glm::length(a.from - camera.eye));
    const float pixel = distance / pixelsPerUnitAtOne;
    const auto triangles = arrowTriangles(a, camera.eye, 0.5f * widthPx * pixel, 5.0f * widthPx * pixel);
    m_impl->flat.set("u_Color", a.colour);
    drawPositions(triangles, GL_TRIANGLES);
  }
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
}

}  // namespace lightlab

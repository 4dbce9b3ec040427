#include "render/overlay_renderer.hpp"
#include "render/shader_program.hpp"

#include "gl/gl.hpp"
#include "gl/program.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdint>
#include <unordered_map>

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

namespace {

// The candidates the sample is drawn from: the vertices with their normals,
// or the triangles' centroids with their face normals.
std::vector<NormalSample> normalCandidates(const TriangleMesh& mesh, bool faces) {
  std::vector<NormalSample> all;
  if (!faces) {
    all.reserve(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 n = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f);
      const float length = glm::length(n);
      if (length > 0.0f) {
        all.push_back({mesh.positions[i], n / length});
      }
    }
    return all;
  }
  all.reserve(mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    if (length > 0.0f) {
      all.push_back({(a + b + c) / 3.0f, n / length});
    }
  }
  return all;
}

// One point per occupied cube of side `cell`: the one nearest the cube's
// centre (ties to the earlier point, so the choice never depends on hashing).
std::vector<NormalSample> onePerCell(const std::vector<NormalSample>& all, const glm::vec3& origin, float cell) {
  struct Best {
    std::size_t index;
    float distance2;
  };
  std::unordered_map<std::uint64_t, Best> cells;
  cells.reserve(all.size() / 4 + 16);
  std::vector<std::uint64_t> order;  // cells in the order first met, for a stable result
  for (std::size_t i = 0; i < all.size(); ++i) {
    const glm::vec3 q = (all[i].position - origin) / cell;
    const glm::vec3 f = glm::floor(q);
    const auto key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(f.x) & 0x1FFFFFu) << 42) |
                     (static_cast<std::uint64_t>(static_cast<std::uint32_t>(f.y) & 0x1FFFFFu) << 21) |
                     static_cast<std::uint64_t>(static_cast<std::uint32_t>(f.z) & 0x1FFFFFu);
    const glm::vec3 d = q - (f + 0.5f);
    const float d2 = glm::dot(d, d);
    const auto [it, inserted] = cells.try_emplace(key, Best{i, d2});
    if (inserted) {
      order.push_back(key);
    } else if (d2 < it->second.distance2) {
      it->second = Best{i, d2};
    }
  }
  std::vector<NormalSample> chosen;
  chosen.reserve(order.size());
  for (std::uint64_t key : order) {
    chosen.push_back(all[cells[key].index]);
  }
  return chosen;
}

}  // namespace

std::vector<NormalSample> sampleNormals(const TriangleMesh& mesh, std::size_t maxCount, bool faces) {
  std::vector<NormalSample> all = normalCandidates(mesh, faces);
  if (all.size() <= maxCount || maxCount == 0) {
    return maxCount == 0 ? std::vector<NormalSample>{} : all;
  }
  Aabb box;
  double area = 0.0;
  for (const NormalSample& s : all) {
    box.include(s.position);
  }
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
    area += 0.5 * static_cast<double>(glm::length(glm::cross(b - a, c - a)));
  }
  // A surface of area A meets about A / cell² cubes of side `cell`; start
  // there and grow the cubes until the sample fits (a curved surface meets
  // more cubes than a flat one of the same area).
  const float diagonal = glm::length(box.extent());
  float cell = area > 0.0 ? static_cast<float>(std::sqrt(area / static_cast<double>(maxCount)))
                          : diagonal / static_cast<float>(maxCount);
  cell = std::max(cell, 1e-6f * std::max(1.0f, diagonal));
  const glm::vec3 origin = box.min - glm::vec3(0.5f * cell);
  std::vector<NormalSample> chosen;
  for (int attempt = 0; attempt < 200; ++attempt, cell *= 1.15f) {
    chosen = onePerCell(all, origin, cell);
    if (chosen.size() <= maxCount) {
      return chosen;
    }
  }
  chosen.resize(maxCount);  // only for positions that are not finite
  return chosen;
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

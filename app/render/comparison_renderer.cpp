#include "render/comparison_renderer.hpp"
#include "render/shader_program.hpp"

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"

#include <algorithm>
#include <cstdlib>

namespace lightlab {

namespace {

void append(RenderReport& into, RenderReport from) {
  for (std::string& p : from.problems) {
    if (std::find(into.problems.begin(), into.problems.end(), p) == into.problems.end()) {
      into.problems.push_back(std::move(p));
    }
  }
}

}  // namespace

RenderReport drawSplit(SceneRenderer& renderer, const Scene& left, const Scene& right, const Camera& camera,
                       MeshLibrary& meshes, const std::filesystem::path& baseFolder, Viewport viewport,
                       const RenderOptions& options, int splitX) {
  return drawSplit(renderer, left, renderer, right, camera, meshes, baseFolder, viewport, options, splitX);
}

RenderReport drawSplit(SceneRenderer& leftRenderer, const Scene& left, SceneRenderer& rightRenderer, const Scene& right,
                       const Camera& camera, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
                       Viewport viewport, const RenderOptions& options, int splitX) {
  splitX = std::clamp(splitX, 0, viewport.width);
  RenderReport report;
  // draw() clears and draws the whole viewport; the scissor keeps each pass
  // to its side, both with the full viewport's projection.
  glEnable(GL_SCISSOR_TEST);
  if (splitX > 0) {
    glScissor(0, 0, splitX, viewport.height);
    report = leftRenderer.draw(left, camera, meshes, baseFolder, viewport, options);
  }
  if (splitX < viewport.width) {
    glScissor(splitX, 0, viewport.width - splitX, viewport.height);
    append(report, rightRenderer.draw(right, camera, meshes, baseFolder, viewport, options));
  }
  glDisable(GL_SCISSOR_TEST);
  return report;
}

DifferenceMeasure measureDifference(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b, int width,
                                    int height) {
  DifferenceMeasure m;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (a.size() < count * 4 || b.size() < count * 4) {
    return m;
  }
  for (std::size_t i = 0; i < count; ++i) {
    int d = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(int(a[i * 4 + c]) - int(b[i * 4 + c])));
    }
    if (d > 0) {
      ++m.differing;
    }
    if (d > m.maxDifference) {
      m.maxDifference = d;
      m.x = static_cast<int>(i % static_cast<std::size_t>(width));
      m.y = static_cast<int>(i / static_cast<std::size_t>(width));
    }
  }
  return m;
}

struct DifferenceRenderer::Impl {
  gl::Program composite;
  gl::Framebuffer a;  // the two scenes' images, sampled by the composite
  gl::Framebuffer b;
  GLuint vao = 0;
};

DifferenceRenderer::DifferenceRenderer() : m_impl(std::make_unique<Impl>()) {}

DifferenceRenderer::~DifferenceRenderer() {
  if (m_impl->vao)
    glDeleteVertexArrays(1, &m_impl->vao);
}

std::unique_ptr<DifferenceRenderer> DifferenceRenderer::create(const ShaderFileSource& shaders, std::string* error) {
  std::unique_ptr<DifferenceRenderer> r(new DifferenceRenderer());
  r->m_impl->composite = buildProgram(shaders, {"fullscreen.vert", "difference.frag", {}}, error);
  if (!r->m_impl->composite.valid()) {
    return nullptr;
  }
  glGenVertexArrays(1, &r->m_impl->vao);  // core profile draws need a VAO, even with no attributes
  return r;
}

RenderReport DifferenceRenderer::draw(SceneRenderer& renderer, const Scene& a, const Scene& b, const Camera& camera,
                                      MeshLibrary& meshes, const std::filesystem::path& baseFolder, Viewport viewport,
                                      const RenderOptions& options, float gain) {
  return draw(renderer, a, renderer, b, camera, meshes, baseFolder, viewport, options, gain);
}

RenderReport DifferenceRenderer::draw(SceneRenderer& rendererA, const Scene& a, SceneRenderer& rendererB,
                                      const Scene& b, const Camera& camera, MeshLibrary& meshes,
                                      const std::filesystem::path& baseFolder, Viewport viewport,
                                      const RenderOptions& options, float gain) {
  Impl& d = *m_impl;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  if (!d.a.valid() || d.a.width() != viewport.width || d.a.height() != viewport.height) {
    d.a = gl::Framebuffer(viewport.width, viewport.height, gl::ColourStorage::Texture);
    d.b = gl::Framebuffer(viewport.width, viewport.height, gl::ColourStorage::Texture);
  }
  RenderReport report;
  if (!d.a.valid() || !d.b.valid()) {
    report.problems.emplace_back("the difference view cannot create its offscreen images");
    return report;
  }
  d.a.bind();
  report = rendererA.draw(a, camera, meshes, baseFolder, viewport, options);
  d.b.bind();
  append(report, rendererB.draw(b, camera, meshes, baseFolder, viewport, options));

  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  glViewport(0, 0, viewport.width, viewport.height);
  glDisable(GL_DEPTH_TEST);
  d.composite.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, d.a.texture());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, d.b.texture());
  d.composite.set("u_ImageA", 0);
  d.composite.set("u_ImageB", 1);
  d.composite.set("u_Gain", gain);
  glBindVertexArray(d.vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glEnable(GL_DEPTH_TEST);
  return report;
}

DifferenceMeasure DifferenceRenderer::measureLast() const {
  if (!m_impl->a.valid()) {
    return {};
  }
  const auto a = m_impl->a.readRgba();
  const auto b = m_impl->b.readRgba();
  return measureDifference(a, b, m_impl->a.width(), m_impl->a.height());
}

}  // namespace lightlab

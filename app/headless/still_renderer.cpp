#include "headless/still_renderer.hpp"

#include "headless/egl_context.hpp"
#include "labels/label_painter.hpp"
#include "labels/view_labels.hpp"
#include "render/offscreen_render.hpp"

#include <iostream>

namespace lightlab {

StillRenderer::~StillRenderer() = default;

std::unique_ptr<StillRenderer> StillRenderer::create(const Options& options, std::string* error) {
  std::unique_ptr<StillRenderer> r(new StillRenderer());
  r->m_options = options;
  r->m_context = HeadlessContext::create(error);
  if (!r->m_context) {
    return nullptr;
  }
  if (options.verbose) {
    std::cerr << "lightlab render: " << r->m_context->description() << "\n";
  }
  std::string shaderError;
  r->m_renderer = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &shaderError);
  if (!r->m_renderer) {
    *error = "shaders failed to build:\n" + shaderError;
    return nullptr;
  }
  if (options.labels) {
    std::string fontError;
    auto painter = LabelPainter::load(labelFontPath(), &fontError);
    if (!painter) {
      *error = "--labels: " + fontError;
      return nullptr;
    }
    r->m_painter = std::make_unique<LabelPainter>(std::move(*painter));
  }
  return r;
}

std::optional<RgbaImage> StillRenderer::render(const Scene& scene, const std::filesystem::path& baseFolder, int width,
                                               int height, const std::string& source, std::string* error) {
  RenderOptions options;
  options.drawLightMarkers = m_options.lightMarkers;
  RenderReport report;
  std::string problem;
  auto image = renderOffscreen(*m_renderer, scene, m_meshes, baseFolder, width, height, options, &report, &problem);
  if (!image) {
    *error = source + ": " + problem;
    return std::nullopt;
  }
  if (!report.problems.empty()) {
    error->clear();
    for (const std::string& p : report.problems) {
      *error += (error->empty() ? "" : "\n") + source + ": " + p;
    }
    return std::nullopt;
  }
  if (m_painter) {
    const Viewport viewport{width, height};
    const Camera camera = effectiveCamera(scene, m_meshes, baseFolder, viewport.aspect());
    m_painter->paint(*image, exponentLabels(scene, camera, viewport), defaultLabelHeight(height));
  }
  return image;
}

}  // namespace lightlab

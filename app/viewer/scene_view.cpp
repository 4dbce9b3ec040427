#include "viewer/scene_view.hpp"

#include "gl/window_framebuffer.hpp"
#include "render/offscreen_render.hpp"
#include "render/surface_probe.hpp"
#include "ui/notices.hpp"
#include "ui/teach_panels.hpp"
#include "viewer/exercise_session.hpp"
#include "viewer/teach_tools.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

RenderReport SceneView::drawContent(const Shown& shown, Viewport vp) {
  const Camera camera = effectiveCamera(shown.scene, shown.meshes, shown.base, vp.aspect());
  if (shown.exercise && shown.exercise->active()) {
    return shown.exercise->draw(*shown.renderer, shown.scene, camera, shown.meshes, shown.base, vp, shown.options);
  }
  return shown.teach.draw(*shown.renderer, shown.scene, shown.ui, camera, shown.meshes, shown.base, vp, shown.options);
}

void SceneView::draw(const Shown& shown, const ViewRect& view, WindowSize framebuffer, WindowSize windowSize,
                     Notices& notices, double now) {
  const float sx = static_cast<float>(framebuffer.width) / static_cast<float>(std::max(1, windowSize.width));
  const float sy = static_cast<float>(framebuffer.height) / static_cast<float>(std::max(1, windowSize.height));
  const int x = static_cast<int>(std::lround(view.x * sx));
  const int w = std::max(1, static_cast<int>(std::lround(view.width * sx)));
  const int h = std::max(1, static_cast<int>(std::lround(view.height * sy)));
  const int top = static_cast<int>(std::lround(view.y * sy));

  gl::clearWindow(framebuffer.width, framebuffer.height, 0.11f, 0.12f, 0.14f);
  if (!shown.renderer) {
    return;
  }
  if (!m_target.valid() || m_target.width() != w || m_target.height() != h) {
    m_drawn.forget();
    m_target = gl::Framebuffer(w, h);
    if (!m_target.valid()) {
      return;
    }
  }
  const Viewport vp{w, h};
  const bool sceneAlone = !(shown.exercise && shown.exercise->active()) && shown.teach.drawsTheSceneAlone(shown.ui);
  // What the picture is made of, read before a draw (to skip it) and after
  // one (a draw may itself load a mesh or take a simplified copy into use).
  const auto inputsNow = [&] {
    return ViewInputs{shown.scene,
                      shown.base,
                      effectiveCamera(shown.scene, shown.meshes, shown.base, vp.aspect()),
                      shown.options,
                      vp,
                      shown.renderer,
                      shown.renderer->revision(),
                      shown.meshes.detail(),
                      shown.meshes.revision()};
  };
  if (sceneAlone && m_drawn.sameAs(inputsNow())) {
    // Nothing the picture is made of changed (a panel did): show it again.
    gl::copyToWindow(m_target, x, top, framebuffer.width, framebuffer.height);
    return;
  }
  m_target.bind();
  const RenderReport report = drawContent(shown, vp);
  if (sceneAlone) {
    m_drawn.remember(inputsNow());
  } else {
    m_drawn.forget();
  }
  gl::copyToWindow(m_target, x, top, framebuffer.width, framebuffer.height);

  std::string text;
  for (const std::string& p : report.problems) {
    text += (text.empty() ? "" : "\n") + p;
  }
  if (!text.empty() && text != m_lastProblems) {
    notices.error(formatted(i18n::tr("Some objects cannot be drawn:\n%s"), text.c_str()), now);
  }
  m_lastProblems = text;
}

ScreenshotCapture::Sources SceneView::screenshotSources(const Shown& shown, const ViewRect& view,
                                                        WindowSize framebuffer, Notices& notices, double now) {
  ScreenshotCapture::Sources sources;
  sources.viewAt = [this, &shown, framebuffer](int w, int h, std::string* error) -> std::optional<RgbaImage> {
    if (!shown.renderer) {
      *error = i18n::tr("the shaders did not build");
      return std::nullopt;
    }
    // Drawn again at the asked size (a framed camera depends on the aspect).
    auto image = drawOffscreen(
        w, h, [&](Viewport vp) { drawContent(shown, vp); }, error);
    gl::bindWindow(framebuffer.width, framebuffer.height);
    return image;
  };
  sources.viewAsDrawn = [this]() -> std::optional<RgbaImage> {
    if (!m_target.valid()) {
      return std::nullopt;
    }
    return RgbaImage{m_target.width(), m_target.height(), m_target.readRgba()};
  };
  sources.window = [framebuffer]() {
    return RgbaImage{framebuffer.width, framebuffer.height, gl::readWindow(framebuffer.width, framebuffer.height)};
  };
  sources.paintLabels = [this, &shown, view, &notices, now](RgbaImage& image) {
    paintLabels(shown, view, image, notices, now);
  };
  return sources;
}

// The text ImGui draws over the view on screen, painted into a screenshot
// of the view and scaled with the image.
void SceneView::paintLabels(const Shown& shown, const ViewRect& view, RgbaImage& image, Notices& notices, double now) {
  const Viewport vp{image.width, image.height};
  const float scale = static_cast<float>(image.height) / std::max(1.0f, view.height);
  const float height = viewLabelHeight() * scale;
  const Camera camera = effectiveCamera(shown.scene, shown.meshes, shown.base, vp.aspect());
  TeachState teach = shown.ui.teach;
  if (teach.probeOpen && teach.probe) {
    // Read with this image's camera (a framed camera depends on the aspect).
    teach.probeReading = readProbe(shown.scene, shown.meshes, shown.base, camera, *teach.probe, shown.options);
  }
  const std::vector<ViewLabel> labels = viewLabelsFor(shown.scene, shown.ui, teach, camera, vp, height);
  if (labels.empty()) {
    return;
  }
  if (!m_labelPainter) {
    std::string error;
    m_labelPainter = LabelPainter::load(labelFontPath(), &error);
    if (!m_labelPainter) {
      notices.error(formatted(i18n::tr("Screenshot labels not drawn: %s"), error.c_str()), now);
      return;
    }
  }
  m_labelPainter->paint(image, labels, height);
  if (teach.split != SplitMode::Off && !teach.difference) {
    paintDivider(image, teach.divider * static_cast<float>(image.width), 2.0f * scale, 0xC8FFFFFFu);
  }
}

}  // namespace lightlab

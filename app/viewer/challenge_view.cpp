#include "viewer/challenge_view.hpp"

#include "gl/window_framebuffer.hpp"
#include "render/challenge_images.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"
#include "ui/notices.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace lightlab {

ChallengeView::ChallengeView() {
  const char* path = std::getenv("LIGHTLAB_CHALLENGE_LOG");
  if (path != nullptr && *path != '\0') {
    m_log.reset(std::fopen(path, "a"));
    if (!m_log) {
      std::cerr << "lightlab: LIGHTLAB_CHALLENGE_LOG: cannot open " << path << " for appending\n";
    }
  }
}

void ChallengeView::draw(SceneRenderer* renderer, const Scene& live, const Challenge& challenge, MeshLibrary& meshes,
                         const std::filesystem::path& base, const ViewRect& view, WindowSize framebuffer,
                         WindowSize windowSize, Notices& notices, double now) {
  const float sx = static_cast<float>(framebuffer.width) / static_cast<float>(std::max(1, windowSize.width));
  const float sy = static_cast<float>(framebuffer.height) / static_cast<float>(std::max(1, windowSize.height));
  const int x = static_cast<int>(std::lround(view.x * sx));
  const int top = static_cast<int>(std::lround(view.y * sy));
  const int w = std::max(1, static_cast<int>(std::lround(view.width * sx)) / 2);  // each half
  const int h = std::max(1, static_cast<int>(std::lround(view.height * sy)));

  gl::clearWindow(framebuffer.width, framebuffer.height, 0.11f, 0.12f, 0.14f);
  if (!renderer) {
    return;
  }
  if (!m_challenge || *m_challenge != challenge) {
    m_challenge = challenge;  // another challenge: its answer hidden again, its score to measure
    m_panel = ChallengePanelState{};
    m_live.reset();
  }
  if (!m_live || *m_live != live) {
    m_live = live;
    const SceneParseResult target = challengeTarget(live, challenge);
    m_target = target.scene;
    m_width = 0;  // measure again
    if (!target.ok()) {
      m_panel.score.reset();
      m_panel.problem = formatted(i18n::tr("The target cannot be drawn:\n%s"), target.describe().c_str());
      notices.error(m_panel.problem, now);
    }
  }
  if (!m_target) {
    return;
  }
  if (!m_left.valid() || m_left.width() != w || m_left.height() != h) {
    m_left = gl::Framebuffer(w, h);
    m_right = gl::Framebuffer(w, h);
    if (!m_left.valid() || !m_right.valid()) {
      return;
    }
  }
  const RenderOptions options = challengeRenderOptions();
  const auto drawInto = [&](gl::Framebuffer& target, const Scene& scene) {
    target.bind();
    const Viewport vp{w, h};
    const Camera camera = effectiveCamera(scene, meshes, base, vp.aspect());
    renderer->draw(scene, camera, meshes, base, vp, options);
  };
  drawInto(m_left, *m_target);
  drawInto(m_right, live);
  gl::copyToWindow(m_left, x, top, framebuffer.width, framebuffer.height);
  gl::copyToWindow(m_right, x + w, top, framebuffer.width, framebuffer.height);
  if (m_width != w || m_height != h) {
    measure(*renderer, live, challenge, meshes, base, w, h);
    gl::bindWindow(framebuffer.width, framebuffer.height);
  }
}

void ChallengeView::measure(SceneRenderer& renderer, const Scene& live, const Challenge& challenge, MeshLibrary& meshes,
                            const std::filesystem::path& base, int width, int height) {
  m_width = width;
  m_height = height;
  std::string error;
  const auto images = renderChallenge(renderer, live, challenge, meshes, base, width, height, &error);
  if (!images) {
    m_panel.score.reset();
    m_panel.problem = formatted(i18n::tr("No score: %s"), error.c_str());
    return;
  }
  m_panel.problem.clear();
  m_panel.score = scoreChallenge(*images);
  if (m_log) {
    const ChallengeScore& s = *m_panel.score;
    std::fprintf(m_log.get(), "%.6f %.4f %.6f %d\n", s.shareWithin, s.meanDifference, s.bestShare, s.matched() ? 1 : 0);
    std::fflush(m_log.get());
  }
}

}  // namespace lightlab

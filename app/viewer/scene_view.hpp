#pragma once

#include "gl/framebuffer.hpp"
#include "labels/label_painter.hpp"
#include "render/scene_renderer.hpp"
#include "ui/ui_state.hpp"
#include "viewer/drawn_view.hpp"
#include "viewer/screenshot_capture.hpp"
#include "window/window.hpp"

#include "lightlab/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

class ExerciseSession;
class MeshLibrary;
class Notices;
class TeachTools;

/// The 3D view: the scene as it is now (plain, split or difference view,
/// the probe's arrows, normals) drawn into the window at the view's place,
/// and the same picture for a screenshot, at any size, with the labels the
/// view shows over it painted in. It owns the view's framebuffer and the
/// screenshot label painter; the scene, the tools and the renderer are
/// lent to it for each call.
class SceneView {
 public:
  /// What one frame's view shows. References: valid for the call they are
  /// passed to (and for the Sources it returns, which are used at once).
  struct Shown {
    const Scene& scene;
    const std::filesystem::path& base;  ///< the scene's folder (relative glTF paths)
    UiState& ui;
    MeshLibrary& meshes;
    TeachTools& teach;
    SceneRenderer* renderer;  ///< null when the shaders did not build: the view stays empty
    RenderOptions options;
    ExerciseSession* exercise;  ///< while one is open, it draws the view (yours | reference); or null
  };

  /// Clears the window and draws the view into its rectangle `view`
  /// (window coordinates; `framebuffer` / `windowSize` give the pixel
  /// scale). Objects that cannot be drawn are reported once as a notice.
  void draw(const Shown& shown, const ViewRect& view, WindowSize framebuffer, WindowSize windowSize, Notices& notices,
            double now);

  /// Where ScreenshotCapture takes its pixels from, this frame.
  ScreenshotCapture::Sources screenshotSources(const Shown& shown, const ViewRect& view, WindowSize framebuffer,
                                               Notices& notices, double now);

  /// Frees the GL objects; call while the context is current.
  void releaseGl() {
    m_target = gl::Framebuffer();
    m_drawn.forget();
  }

 private:
  RenderReport drawContent(const Shown& shown, Viewport vp);
  void paintLabels(const Shown& shown, const ViewRect& view, RgbaImage& image, Notices& notices, double now);

  gl::Framebuffer m_target;                    // the view at its size on screen
  DrawnView m_drawn;                           // what m_target shows, while it is the scene alone
  std::optional<LabelPainter> m_labelPainter;  // loaded with the first labelled screenshot
  std::string m_lastProblems;                  // so a problem is told once, not every frame
};

}  // namespace lightlab

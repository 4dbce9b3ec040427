#pragma once

#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/camera.hpp"
#include "lightlab/scene.hpp"

#include <cstdint>
#include <filesystem>

namespace lightlab {

/// Everything the 3D view's picture is drawn from when it shows the scene
/// alone (no split, difference view, probe or normals: see
/// TeachTools::drawsTheSceneAlone). References: valid for the call.
struct ViewInputs {
  const Scene& scene;
  const std::filesystem::path& base;
  Camera camera;  ///< as drawn: effectiveCamera at the view's aspect
  const RenderOptions& options;
  Viewport viewport;
  const SceneRenderer* renderer;
  std::uint64_t rendererRevision;  ///< SceneRenderer::revision()
  MeshDetail detail;
  std::uint64_t meshRevision;  ///< MeshLibrary::revision()
};

/// What the view's last picture was drawn from. A frame whose inputs are all
/// the same as the last one's (the mouse over a panel, a tooltip, a menu,
/// typing in a field) shows that picture again instead of drawing it: on
/// llvmpipe the scene takes 10 to 100 ms a frame, the panels a few.
///
/// It keeps its own copies, assigned into (no allocation once it has seen
/// the scene's size), so it can tell any change, not only those the viewer
/// thought to report.
class DrawnView {
 public:
  /// True when a picture drawn from `now` is the one drawn last.
  bool sameAs(const ViewInputs& now) const;
  /// A picture was drawn from `now`.
  void remember(const ViewInputs& now);
  /// The picture is no longer one of these inputs (another kind of view drew).
  void forget() { m_valid = false; }

 private:
  bool m_valid = false;
  Scene m_scene;
  std::filesystem::path m_base;
  Camera m_camera;
  RenderOptions m_options;
  Viewport m_viewport;
  const SceneRenderer* m_renderer = nullptr;
  std::uint64_t m_rendererRevision = 0;
  MeshDetail m_detail = MeshDetail::Full;
  std::uint64_t m_meshRevision = 0;
};

}  // namespace lightlab

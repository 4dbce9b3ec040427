#pragma once

#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"
#include "ui/ui_state.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace lightlab {

/// The Teach menu's tools inside the viewer: the probe's picking and
/// read-outs, the windows, the split and difference views, the overlays.
/// The panels live in ui/teach_panels.hpp, the GL in render/; this object
/// ties them to the viewer's scene, meshes and view.
class TeachTools {
 public:
  TeachTools();
  ~TeachTools();
  TeachTools(const TeachTools&) = delete;
  TeachTools& operator=(const TeachTools&) = delete;

  /// Once per frame, after the viewer's own mouse handling. `orbitClick` is
  /// true on the frame a left click in the view started an orbit (a click
  /// that is released without moving places the probe). Draws the windows
  /// and the labels; returns true when a panel changed the scene.
  bool frame(Scene& scene, UiState& ui, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
             const ViewRect& view, bool orbitClick);

  /// The render options the lesson switches change (normal matrix, terms).
  void adjust(RenderOptions& options, const UiState& ui) const;

  /// Whether draw() draws just `renderer.draw(scene, ...)`: no split, no
  /// difference view, no probe arrows or normals over it.
  bool drawsTheSceneAlone(const UiState& ui) const;

  /// Draws the scene into the bound framebuffer as the comparisons ask
  /// (plain, split or difference), then the probe's arrows and the normals.
  RenderReport draw(SceneRenderer& renderer, const Scene& scene, UiState& ui, const Camera& camera, MeshLibrary& meshes,
                    const std::filesystem::path& baseFolder, Viewport viewport, const RenderOptions& options);

  /// What Show code's Copy asked to put on the clipboard this frame
  /// ("the vertex shader" and its text); the viewer copies it (platform/).
  struct Copy {
    std::string text;
    std::string notice;  ///< "Copied the vertex shader (12 lines)", in the current language
  };
  std::optional<Copy> takeCopy();
  /// Show code reads the page's templates again (a shader file changed, F5).
  void reloadShaders();

  /// A `teach ...` line of a --script (see viewer/script.hpp). Returns an
  /// error message, or nullopt when done.
  std::optional<std::string> command(const std::string& argument, UiState& ui);

  /// Frees the GL objects; call while the context is current.
  void releaseGl();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab

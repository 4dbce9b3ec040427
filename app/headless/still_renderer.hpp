#pragma once

#include "image/png_file.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/scene.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace lightlab {

class HeadlessContext;
class LabelPainter;

/// What `lightlab render` draws one image with: the EGL context, the
/// shaders, the meshes and (with --labels) the label painter, set up once.
/// Stills and every frame of an animation go through render(), so a frame
/// is exactly the still of the same scene.
class StillRenderer {
 public:
  struct Options {
    bool labels = false;        ///< paint each object's exponent under it
    bool lightMarkers = false;  ///< point lights as small spheres
    bool verbose = false;       ///< print the GL renderer on stderr
  };
  /// nullptr with `*error` ("shaders failed to build: ...") when there is
  /// no context, a shader does not build, or the label font is missing.
  static std::unique_ptr<StillRenderer> create(const Options& options, std::string* error);
  ~StillRenderer();
  StillRenderer(const StillRenderer&) = delete;
  StillRenderer& operator=(const StillRenderer&) = delete;

  /// `scene` drawn at width×height (relative glTF paths from `baseFolder`),
  /// labelled when asked; nullopt with `*error` holding every problem, one
  /// per line, each starting with `source` (the input's name).
  std::optional<RgbaImage> render(const Scene& scene, const std::filesystem::path& baseFolder, int width, int height,
                                  const std::string& source, std::string* error);

  MeshLibrary& meshes() { return m_meshes; }

 private:
  StillRenderer() = default;
  Options m_options;
  std::unique_ptr<HeadlessContext> m_context;
  std::unique_ptr<SceneRenderer> m_renderer;
  std::unique_ptr<LabelPainter> m_painter;
  MeshLibrary m_meshes;
};

}  // namespace lightlab

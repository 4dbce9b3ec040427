#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/transform.hpp"
#include "render/mesh_library.hpp"
#include "render/shader_source.hpp"
#include "render/term_view.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace lightlab {

/// Per-draw choices that are not part of a scene file: the teaching switches.
struct RenderOptions {
  NormalTransformMode normalMode = NormalTransformMode::InverseTranspose;
  TermView terms = TermView::All;
  int termLight = 0;  ///< the light whose attenuation TermView::Attenuation shows
  bool drawLightMarkers = false;
  /// With drawLightMarkers: also mark directional lights (a sphere in the
  /// light's direction from the target, with a line pointing at the target).
  bool drawDirectionalMarkers = false;
  friend bool operator==(const RenderOptions&, const RenderOptions&) = default;
};

/// Where a light's marker is drawn, in world space: a point light at its
/// position; a directional light at the camera target plus its direction,
/// scaled to 80% of the view's half-height at the target (so it stays in
/// view). The radius keeps the marker a constant size on screen. Shared with the viewer, which picks markers.
struct LightMarker {
  glm::vec3 position{0.0f};
  float radius = 0.0f;
};
LightMarker lightMarkerFor(const Light& light, const Camera& camera);

/// What a draw call reports back to the caller (the UI shows it).
struct RenderReport {
  std::vector<std::string> problems;  ///< objects that could not be drawn, and why
};

class ProgramCache;

/// Draws a core Scene with the contract's equation through the shaders of
/// shaders/. Needs a current GL 3.3 core context (window or EGL); the same
/// class serves the viewer and the headless renderer, so both draw alike.
/// Each draw uses the lighting program specialised for its scene's variant
/// (render/lighting_variant.hpp), built on first use and cached.
class SceneRenderer {
 public:
  /// Compiles the default variant's program. Returns nullptr and sets
  /// `error` (with file names and lines) when a shader does not compile.
  static std::unique_ptr<SceneRenderer> create(ShaderFileSource shaders, std::string* error);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Recompiles from the shader source: checks the new text with the variant
  /// drawn last and, when it builds, empties the program cache (every other
  /// variant is built again on its next use). On failure keeps the programs
  /// it had and returns false with the compile log in `error`. A variant
  /// that fails later with the new text draws with its last good program,
  /// and the draw's report says why.
  bool reloadShaders(std::string* error);

  /// Builds one program the last drawn scene is likely to need next (the
  /// other lighting model, the other shading mode, a light more or fewer...)
  /// so that switching does not stall a frame; for idle frames. False when
  /// there was nothing left to build.
  bool prepareProgramAhead();
  bool hasProgramsToPrepare() const;

  /// The specialised programs built so far (tests, benchmarks).
  const ProgramCache& programs() const;
  /// Changes when the programs are rebuilt (reloadShaders, useProgramFiles):
  /// the same scene may then draw differently.
  std::uint64_t revision() const;
  /// Whether the GPU copy of the mesh under MeshPart::key `key` is kept
  /// (uploaded and not yet evicted); for tests.
  bool holdsMeshCopy(const std::string& key) const;

  /// Clears the bound framebuffer's `viewport` to the background and draws
  /// the scene with `camera` (see effectiveCamera for camera.frame).
  RenderReport draw(const Scene& scene, const Camera& camera, MeshLibrary& meshes,
                    const std::filesystem::path& baseFolder, Viewport viewport, const RenderOptions& options = {});

  /// Programs from other shader files, for benchmarks and tests that draw the
  /// same geometry differently (pass-through, the bench's minimal shader);
  /// they get the same variant defines. Empties the program cache.
  bool useProgramFiles(const std::string& vertexFile, const std::string& fragmentFile, std::string* error);

 private:
  SceneRenderer();
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab

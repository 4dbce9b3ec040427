#pragma once

// The vector probe's arithmetic: which surface point is under a pixel, and
// the equation there with the numbers the renderer uses, so the read-out
// equals the pixel drawn (to 1/255). No GL: tests run it beside a headless
// render.

#include "render/mesh_library.hpp"
#include "render/probe_reading.hpp"
#include "render/scene_renderer.hpp"

#include <glm/vec2.hpp>

#include <filesystem>
#include <optional>

namespace lightlab {

/// The nearest surface under window point `windowPos` (y down) of a
/// `viewport`-sized image drawn with `camera`, or nullopt for background.
std::optional<SurfaceAnchor> pickSurface(const Scene& scene, MeshLibrary& meshes,
                                         const std::filesystem::path& baseFolder, const Camera& camera,
                                         Viewport viewport, glm::vec2 windowPos);

/// The anchor on the mesh its object has now: `anchor` itself while that is
/// the mesh it was placed on; after a retessellation (or another mesh) the
/// nearest point of the new mesh to where it was, so the probe stays put.
/// Nullopt when the object or its part is gone.
std::optional<SurfaceAnchor> followSurface(const Scene& scene, MeshLibrary& meshes,
                                           const std::filesystem::path& baseFolder, const SurfaceAnchor& anchor);

/// The equation at `anchor` as SceneRenderer::draw computes it with `camera`
/// and `options` (the chosen normal matrix; per-vertex or per-fragment).
/// Nullopt when the anchor no longer names a triangle (object removed, mesh
/// changed or retessellated: see followSurface) or M is singular.
std::optional<ProbeReading> readProbe(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
                                      const Camera& camera, const SurfaceAnchor& anchor,
                                      const RenderOptions& options = {});

}  // namespace lightlab

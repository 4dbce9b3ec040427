#pragma once

#include "assets/gltf_loader.hpp"

#include "lightlab/mesh.hpp"

#include <cstddef>
#include <optional>

namespace lightlab::assets {

/// Meshes with more triangles than this get a simplified copy, drawn while
/// the view is being dragged (issue 13): below it llvmpipe keeps up anyway.
inline constexpr std::size_t kSimplifyAboveTriangles = 200'000;
/// The simplified copy's triangle budget, for orbiting at 1280×720 on
/// llvmpipe with two cores (bench/viewer_frames.py: on the loaded development
/// machine, load 8-16, a 1M-triangle model orbited at 14.5 frames per second
/// with 80 k, 17.3 with 40 k), keeping the silhouette of a million-triangle
/// model within a pixel or two at that size.
inline constexpr std::size_t kSimplifiedTriangles = 50'000;

struct SimplifyOptions {
  std::size_t targetTriangles = kSimplifiedTriangles;
  /// Where the copy's normals are generated, the way the model's were chosen
  /// (Model ▸ Normals), so a flat-shaded model stays flat and creases sharp.
  NormalGeneration normals = NormalGeneration::Smooth;
  float smoothingAngleDeg = 60.0f;
};

/// Whether `mesh` is large enough to be given a simplified copy.
bool wantsSimplifiedCopy(const TriangleMesh& mesh);

/// A copy of `mesh` with at most options.targetTriangles triangles, made with
/// meshoptimizer: vertices at the same position are welded first (the normals
/// are made again, so their splits need not constrain the collapses), then
/// edges are collapsed by the quadric error, which keeps the outline and open
/// borders; when that stops above the budget (the error bound is reached), a
/// clustering pass finishes the job. The copy's positions are a subset of the
/// original's, so its bounds lie within the original's. Its normals are unit
/// length: where the original had one normal at a position (a smooth surface)
/// that normal, elsewhere (creases, flat shading) generated on the copy's
/// triangles as `options` says. nullopt when the mesh is not wanted
/// (wantsSimplifiedCopy) or the result would be empty. Pure CPU; any thread.
std::optional<TriangleMesh> simplifiedCopy(const TriangleMesh& mesh, const SimplifyOptions& options = {});

}  // namespace lightlab::assets

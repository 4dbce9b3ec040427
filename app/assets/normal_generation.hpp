#pragma once

#include "assets/gltf_loader.hpp"

#include "lightlab/mesh.hpp"

namespace lightlab::assets {

/// Gives `mesh` (positions and triangle indices; normals ignored) one normal
/// per vertex. Flat: each triangle's own normal. Smooth: at each corner the
/// area-weighted sum of the normals of the triangles around the same position
/// whose normal is within `smoothingAngleDeg` of this triangle's (creases stay
/// sharp). Vertices are split only where a vertex needs two normals, so a mesh
/// that is smooth everywhere keeps its vertex count. Degenerate triangles
/// contribute nothing; a vertex only they touch gets (0, 0, 1). Linear in the
/// triangle count (at most kMaxClustersPerVertex normals per position).
void generateNormals(TriangleMesh& mesh, NormalGeneration mode, float smoothingAngleDeg);

inline constexpr int kMaxClustersPerVertex = 8;

}  // namespace lightlab::assets

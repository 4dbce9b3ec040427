#pragma once

// The meshes a page draws, from a scene: each built-in as LightLab draws it,
// each glTF model loaded and flattened into one mesh in its object's space.

#include "export/webgl_page.hpp"
#include "render/mesh_library.hpp"

#include "lightlab/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lightlab {

struct ExportMeshes {
  std::vector<ExportMesh> meshes;         ///< each distinct mesh once
  std::vector<std::size_t> objectMeshes;  ///< per scene object, an index into meshes
  Aabb sceneBounds;                       ///< MeshLibrary::sceneBounds: what a framed camera frames
  /// Why a mesh could not be had: "objects[1]: duck.gltf: ..." (the loader's message).
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

/// The meshes of `scene`'s objects through `library` (glTF paths relative to
/// `baseFolder`). A glTF model's parts are baked into one mesh: positions by
/// each node's matrix L, normals by L's normal matrix, left unnormalised, so
/// the page's N(M)·(N(L)·n) = N(M·L)·n is exactly what LightLab draws.
ExportMeshes collectExportMeshes(const Scene& scene, MeshLibrary& library, const std::filesystem::path& baseFolder);

/// One mesh of `resolved`'s parts with their local matrices applied; false
/// with `*error` set when a part's matrix is singular.
bool flattenParts(const ResolvedMesh& resolved, TriangleMesh& out, std::string* error);

}  // namespace lightlab

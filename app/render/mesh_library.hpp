#pragma once

#include "assets/gltf_loader.hpp"

#include "lightlab/camera.hpp"
#include "lightlab/material.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene.hpp"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// One drawable piece of an object: a mesh and where it sits inside the
/// object (identity for built-ins; a glTF node's world matrix for models).
struct MeshPart {
  std::string key;  ///< stable identity for GPU caches
  const TriangleMesh* mesh = nullptr;
  glm::mat4 local{1.0f};
};

struct ResolvedMesh {
  std::vector<MeshPart> parts;
  Aabb bounds;                       ///< in object space, parts' local matrices applied
  std::string error;                 ///< why the mesh could not be had (parts empty then)
  std::vector<std::string> notices;  ///< e.g. "normals were generated"
  /// glTF only: the model's own material mapped to the lecture's parameters
  /// (docs/gltf.md). Scene files keep the material they state; the viewer
  /// may take this one when a model is opened.
  std::optional<Material> modelMaterial;
};

/// Turns a scene object's MeshSource into triangle meshes, building each
/// built-in once per tessellation and (with issue 5) loading glTF files once.
/// Relative glTF paths resolve against `baseFolder` (the scene file's folder).
/// A glTF file is loaded once per path (and per normal-generation setting);
/// a failed load is cached too, so its error is reported once per frame
/// without re-reading the file. forget() drops a path to load it afresh.
class MeshLibrary {
 public:
  const ResolvedMesh& resolve(const MeshSource& source, const std::filesystem::path& baseFolder);

  /// Options for glTF loads from now on (already loaded models stay).
  void setGltfOptions(const GltfLoadOptions& options) { m_gltfOptions = options; }
  const GltfLoadOptions& gltfOptions() const { return m_gltfOptions; }
  /// Drops every cached glTF model (e.g. after the file changed on disk).
  /// ResolvedMesh references obtained before are invalid afterwards.
  void forgetGltfModels();

  /// Changes the tessellation of the curved built-ins and drops the meshes
  /// built at the old one (a slider would otherwise keep every step's mesh).
  /// ResolvedMesh references obtained before are invalid afterwards.
  void setTessellation(Tessellation t);
  Tessellation tessellation() const { return m_tessellation; }

  /// World bounds of all objects of `scene`, for the contract's camera.frame.
  Aabb sceneBounds(const Scene& scene, const std::filesystem::path& baseFolder);

 private:
  struct Entry {
    std::unique_ptr<TriangleMesh> mesh;
    std::vector<std::unique_ptr<TriangleMesh>> gltfMeshes;
    ResolvedMesh resolved;
  };
  Tessellation m_tessellation;
  GltfLoadOptions m_gltfOptions;
  std::uint64_t m_gltfLoads = 0;
  std::map<std::string, Entry> m_entries;
};

/// The camera the scene is drawn with at `aspect`: the scene's own, or framed
/// on the objects' bounds when camera.frame is set.
Camera effectiveCamera(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder, float aspect);

}  // namespace lightlab

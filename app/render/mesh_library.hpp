#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene.hpp"

#include <glm/mat4x4.hpp>

#include <filesystem>
#include <map>
#include <memory>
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
};

/// Turns a scene object's MeshSource into triangle meshes, building each
/// built-in once per tessellation and (with issue 5) loading glTF files once.
/// Relative glTF paths resolve against `baseFolder` (the scene file's folder).
class MeshLibrary {
 public:
  const ResolvedMesh& resolve(const MeshSource& source, const std::filesystem::path& baseFolder);

  void setTessellation(Tessellation t) { m_tessellation = t; }
  Tessellation tessellation() const { return m_tessellation; }

  /// World bounds of all objects of `scene`, for the contract's camera.frame.
  Aabb sceneBounds(const Scene& scene, const std::filesystem::path& baseFolder);

 private:
  struct Entry {
    std::unique_ptr<TriangleMesh> mesh;
    ResolvedMesh resolved;
  };
  Tessellation m_tessellation;
  std::map<std::string, Entry> m_entries;
};

/// The camera the scene is drawn with at `aspect`: the scene's own, or framed
/// on the objects' bounds when camera.frame is set.
Camera effectiveCamera(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder, float aspect);

}  // namespace lightlab

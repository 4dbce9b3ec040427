#pragma once

#include "assets/gltf_loader.hpp"
#include "render/simplified_mesh_builder.hpp"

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
#include <utility>
#include <vector>

namespace lightlab {

/// One drawable piece of an object: a mesh and where it sits inside the
/// object (identity for built-ins; a glTF node's world matrix for models).
struct MeshPart {
  std::string key;  ///< stable identity for GPU caches
  const TriangleMesh* mesh = nullptr;
  glm::mat4 local{1.0f};
  /// A simplified copy's: the key of the full mesh it stands in for, whose
  /// GPU copy the renderer keeps while the copy is drawn (a drag of any
  /// length must not cost the full mesh's upload when it ends). Else empty.
  std::string fullKey;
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

/// Which copy of a large mesh resolve() hands out (see MeshLibrary).
enum class MeshDetail {
  Full,        ///< the mesh as loaded: screenshots, exports, headless renders, a view at rest
  Simplified,  ///< the simplified copy where one is ready, else the full mesh: a view being dragged
};

/// Triangles of a scene's objects, as drawn at a detail and in full.
struct TriangleCounts {
  std::size_t drawn = 0;
  std::size_t full = 0;
  bool simplified() const { return drawn < full; }
};

/// Turns a scene object's MeshSource into triangle meshes, building each
/// built-in once per tessellation and (with issue 5) loading glTF files once.
/// Relative glTF paths resolve against `baseFolder` (the scene file's folder).
/// A glTF file is loaded once per path (and per normal-generation setting);
/// a failed load is cached too, so its error is reported once per frame
/// without re-reading the file. forget() drops a path to load it afresh.
///
/// Simplified copies (issue 13): with enableSimplifiedCopies(), every mesh
/// over assets::kSimplifyAboveTriangles gets a simplified copy, built in the
/// background (SimplifiedMeshBuilder) as soon as the mesh is loaded. resolve()
/// hands the copy out only while setDetail(MeshDetail::Simplified) is in force
/// and the copy is ready; its bounds are the full mesh's, so a framed camera
/// does not move between the two. Off by default: headless renders never
/// build or draw one.
class MeshLibrary {
 public:
  const ResolvedMesh& resolve(const MeshSource& source, const std::filesystem::path& baseFolder);

  /// Builds simplified copies of large meshes loaded from now on.
  void enableSimplifiedCopies() { m_buildCopies = true; }
  /// The detail resolve() hands out from now on (Full unless told).
  void setDetail(MeshDetail detail) { m_detail = detail; }
  MeshDetail detail() const { return m_detail; }
  /// The scene's triangles as resolve() would draw them now, and in full.
  TriangleCounts triangleCounts(const Scene& scene, const std::filesystem::path& baseFolder);
  /// The copy builder (frameShown() from the viewer, waitForAll() in tests).
  SimplifiedMeshBuilder& copyBuilder() { return m_builder; }

  /// Changes whenever what resolve() hands out for a source may have
  /// changed: a mesh built or loaded, models forgotten, another
  /// tessellation or glTF option, a simplified copy taken into use. A view
  /// whose scene, camera and this are unchanged need not be drawn again.
  std::uint64_t revision() const { return m_revision; }

  /// Options for glTF loads from now on (already loaded models stay).
  void setGltfOptions(const GltfLoadOptions& options) {
    m_gltfOptions = options;
    ++m_revision;
  }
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
    std::shared_ptr<const TriangleMesh> mesh;
    std::vector<std::shared_ptr<const TriangleMesh>> gltfMeshes;
    ResolvedMesh resolved;
    // Simplified copies, one per mesh that wants one (by the mesh it copies),
    // and the ResolvedMesh drawing them, made once they are all ready.
    std::vector<std::pair<const TriangleMesh*, std::shared_ptr<PendingCopy>>> copies;
    std::optional<ResolvedMesh> simplified;
  };
  void requestCopies(Entry& entry);
  const ResolvedMesh& atDetail(Entry& entry);

  SimplifiedMeshBuilder m_builder;
  bool m_buildCopies = false;
  MeshDetail m_detail = MeshDetail::Full;
  Tessellation m_tessellation;
  GltfLoadOptions m_gltfOptions;
  std::uint64_t m_gltfLoads = 0;
  std::uint64_t m_revision = 0;
  std::map<std::string, Entry> m_entries;
  // resolve()'s key, built in place; a glTF reference's key by what it is made of.
  std::string m_keyBuffer;
  struct GltfKey {
    std::string ref;
    std::filesystem::path base;
    std::filesystem::path path;  // base / ref
    NormalGeneration normals;
    float smoothingAngleDeg;
    std::string key;
  };
  std::vector<GltfKey> m_gltfKeys;
};

/// The camera the scene is drawn with at `aspect`: the scene's own, or framed
/// on the objects' bounds when camera.frame is set.
Camera effectiveCamera(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder, float aspect);

}  // namespace lightlab

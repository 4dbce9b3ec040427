#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/material.hpp"
#include "lightlab/mesh.hpp"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lightlab {

/// How normals are made for a glTF mesh that has none (docs/gltf.md).
enum class NormalGeneration {
  Flat,    ///< every triangle its own face normal (vertices split where needed)
  Smooth,  ///< area-weighted average of the faces around a vertex, except across creases
};

/// Limits and choices for loading a glTF model. The limits guard memory
/// against hostile files; the defaults are far above any teaching model.
struct GltfLoadOptions {
  NormalGeneration normals = NormalGeneration::Smooth;
  /// Smooth only: faces whose normals differ by more than this many degrees
  /// do not share a vertex normal (a crease). 180 smooths everything.
  float smoothingAngleDeg = 60.0f;
  std::uint64_t maxVertices = 50'000'000;   ///< over all meshes drawn
  std::uint64_t maxIndices = 150'000'000;   ///< over all meshes drawn (50 M triangles)
  std::uint64_t maxFileBytes = 1ull << 30;  ///< the .gltf/.glb itself, and each external buffer
  std::uint64_t maxImageFileBytes = 64ull << 20;
  int maxTextureSize = 8192;                    ///< width and height of a base colour texture that is averaged
  std::uint64_t maxDrawnInstances = 1'000'000;  ///< node × mesh pairs
  /// False refuses every external URI (only data URIs and the GLB BIN chunk);
  /// for loading from memory without a folder, e.g. the fuzzer.
  bool allowExternalFiles = true;
};

/// One glTF mesh, all its triangle primitives merged, in the mesh's own space.
struct GltfMesh {
  TriangleMesh mesh;
  int sourceMesh = -1;  ///< index in the file's meshes[]
  std::string name;
  /// Sums over the triangle primitives of the file's own accessor counts
  /// (POSITION counts; index accessor counts, or the vertex count when not
  /// indexed), before strips and fans are converted or vertices split for
  /// generated normals.
  std::uint64_t sourceVertexCount = 0;
  std::uint64_t sourceIndexCount = 0;
  bool normalsGenerated = false;
};

/// A mesh drawn by a node of the scene, with the node's world matrix.
struct GltfInstance {
  std::size_t mesh = 0;  ///< index into GltfModel::meshes
  int node = -1;         ///< index in the file's nodes[]
  glm::mat4 world{1.0f};
};

struct GltfModel {
  std::vector<GltfMesh> meshes;
  std::vector<GltfInstance> instances;  ///< at least one
  /// The first drawn primitive's material mapped to the lecture's parameters
  /// (docs/gltf.md); nullopt when that primitive has none (keep the scene's).
  std::optional<Material> material;
  std::string materialName;
  Aabb bounds;     ///< of all instances, world matrices applied
  int scene = -1;  ///< which of the file's scenes was loaded (-1: none declared, root nodes used)
};

struct GltfLoadResult {
  std::optional<GltfModel> model;  ///< set on success
  /// On failure: "<file>: <where>: <what is wrong>", e.g.
  /// "duck.gltf: accessors[3]: bufferView 2 range 0..4096 is past the end of buffer 0 (1024 bytes)".
  std::string error;
  /// Things the user should know that did not stop loading ("normals were
  /// generated", "points and lines were skipped", ...), also on success.
  std::vector<std::string> notices;
  bool ok() const { return model.has_value(); }
};

/// Loads a .gltf (external or data-URI buffers) or .glb file: the triangle
/// primitives of the default scene (or scene 0). Never throws; every problem
/// with the file is an error or a notice in the result. External files are
/// read only from inside the model's folder.
GltfLoadResult loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

/// The same from bytes in memory; `name` is used in messages and `folder` for
/// external URIs (set options.allowExternalFiles = false to refuse them all).
GltfLoadResult loadGltfFromMemory(std::span<const std::uint8_t> bytes, const std::string& name,
                                  const std::filesystem::path& folder, const GltfLoadOptions& options = {});

}  // namespace lightlab

#pragma once

#include "lightlab/camera.hpp"
#include "lightlab/light.hpp"
#include "lightlab/material.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/parameters.hpp"
#include "lightlab/shading.hpp"
#include "lightlab/transform.hpp"

#include <glm/vec3.hpp>

#include <string>
#include <variant>
#include <vector>

namespace lightlab {

/// A glTF file named by a scene; `path` as written in the file (relative
/// paths are relative to the scene file's folder, resolved by the loader).
struct GltfMeshRef {
  std::string path;
  friend bool operator==(const GltfMeshRef&, const GltfMeshRef&) = default;
};

using MeshSource = std::variant<BuiltinMesh, GltfMeshRef>;

struct SceneObject {
  MeshSource mesh = BuiltinMesh::Cube;
  TransformStack transforms;
  Material material;

  glm::mat4 modelMatrix() const { return composeModelMatrix(transforms); }
  friend bool operator==(const SceneObject&, const SceneObject&) = default;
};

struct LightingSettings {
  LightingModel model = LightingModel::Phong;
  ShadingMode shading = ShadingMode::Fragment;
  /// Extension of the contract (docs/scene-format.md): "none" by default.
  SpecularNormalisation normalisation = SpecularNormalisation::None;
  friend bool operator==(const LightingSettings&, const LightingSettings&) = default;
};

/// A scene of the contract (docs/scene-contract.md, docs/scene-format.md).
struct Scene {
  int version = 1;
  glm::vec3 background{parameters::kBackground.defaultValue};
  Camera camera;
  LightingSettings lighting;
  std::vector<Light> lights{Light{}};
  std::vector<SceneObject> objects{SceneObject{}};

  friend bool operator==(const Scene&, const Scene&) = default;
};

inline constexpr int kSceneVersion = 1;

/// Inputs for shade() from a scene and one of its objects.
ShadingInputs shadingInputsFor(const Scene& scene, const SceneObject& object);

}  // namespace lightlab

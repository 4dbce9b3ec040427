#pragma once

#include "render/mesh_library.hpp"
#include "ui/ui_state.hpp"

#include "lightlab/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// True for the files File ▸ Open, Ctrl+O and a drop treat as models: .gltf
/// and .glb (any letter case). Everything else opens as a scene.
bool isModelFile(const std::filesystem::path& path);

/// Of files dropped together (not empty), the one to open: a model, scene
/// or PNG before the buffers and images that came with it, so a .gltf
/// dropped with its .bin opens the model.
const std::string& fileToOpenOfDropped(const std::vector<std::string>& dropped);

struct ModelOpenResult {
  std::optional<Scene> scene;        ///< nullopt: the model did not load (see error)
  std::string error;                 ///< the loader's message (file, place, problem)
  std::vector<std::string> notices;  ///< the loader's notices ("normals were generated", ...)
};

/// The scene after opening the model at `modelPath` in `current` (whose
/// relative glTF paths resolve against `currentBase`): one object whose mesh
/// is the model (an absolute path), with the model's material when the file
/// has one (else the current object's), no transforms; the camera framed on
/// the model's bounds from the current direction, near/far following them;
/// point lights moved and scaled with the object so that they light it as
/// they lit the previous one. Lighting, background and the other lights stay.
/// The model is loaded through `meshes` (afresh: a cached copy is dropped),
/// so the first draw finds it cached. A file that does not load leaves
/// `current` alone: nullopt with the loader's error.
ModelOpenResult sceneWithModel(const Scene& current, const std::filesystem::path& currentBase,
                               const std::filesystem::path& modelPath, std::size_t selectedObject, MeshLibrary& meshes,
                               float aspect);

/// `scene` with every relative glTF path (which resolves against `base`, the
/// scene file's folder) made absolute. The viewer keeps its scene this way,
/// so a path keeps naming the same file whatever folder the scene is saved to.
Scene absoluteGltfPaths(const Scene& scene, const std::filesystem::path& base);

/// `scene` (absolute glTF paths) as it is written to a file in `folder`:
/// each glTF path relative to `folder` when the model lies in that folder or
/// below it (so the two can be moved together), else absolute.
Scene gltfPathsForFolder(const Scene& scene, const std::filesystem::path& folder);

/// The Model file panel's normals choice made the loader's: the models
/// loaded with the old choice are forgotten (they are not needed again).
void applyNormalChoice(const ModelFileUi& panel, MeshLibrary& meshes);

/// Fills the Model file panel's path and notices for the selected object
/// (cleared when it is a built-in mesh).
void showSelectedModel(const Scene& scene, const std::filesystem::path& base, int selectedObject, MeshLibrary& meshes,
                       ModelFileUi& panel);

}  // namespace lightlab

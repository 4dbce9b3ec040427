#include "viewer/model_open.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>

namespace lightlab {

namespace fs = std::filesystem;

bool isModelFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb";
}

const std::string& fileToOpenOfDropped(const std::vector<std::string>& dropped) {
  const auto main = std::find_if(dropped.begin(), dropped.end(), [](const std::string& d) {
    const std::string ext = std::filesystem::path(d).extension().string();
    return ext == ".gltf" || ext == ".glb" || ext == ".json" || ext == ".png";
  });
  return main != dropped.end() ? *main : dropped.front();
}

namespace {

// A box's centre and bounding-sphere radius; an empty box counts as the
// slides' cube, [-1,1]³.
void sphereOf(const Aabb& box, glm::vec3* centre, float* radius) {
  if (box.empty()) {
    *centre = glm::vec3(0.0f);
    *radius = std::sqrt(3.0f);
    return;
  }
  *centre = box.centre();
  *radius = std::max(0.5f * glm::length(box.extent()), 1e-6f);
}

}  // namespace

ModelOpenResult sceneWithModel(const Scene& current, const fs::path& currentBase, const fs::path& modelPath,
                               std::size_t selectedObject, MeshLibrary& meshes, float aspect) {
  ModelOpenResult result;
  std::error_code ec;
  const fs::path absolute = fs::absolute(modelPath, ec).lexically_normal();
  if (ec) {
    result.error = modelPath.string() + ": " + ec.message();
    return result;
  }
  const Aabb oldBounds = meshes.sceneBounds(current, currentBase);
  // Opened on purpose: read the file again even if an earlier version is cached.
  meshes.forgetGltfModels();
  const GltfMeshRef ref{absolute.string()};
  const ResolvedMesh& resolved = meshes.resolve(ref, fs::path());
  result.notices = resolved.notices;
  if (!resolved.error.empty()) {
    result.error = resolved.error;
    return result;
  }

  Scene scene = current;
  SceneObject object;
  object.mesh = ref;
  const std::size_t keep = std::min(selectedObject, current.objects.size() - 1);
  object.material = resolved.modelMaterial.value_or(current.objects[keep].material);
  scene.objects = {object};

  glm::vec3 oldCentre, newCentre;
  float oldRadius = 1.0f, newRadius = 1.0f;
  sphereOf(oldBounds, &oldCentre, &oldRadius);
  sphereOf(resolved.bounds, &newCentre, &newRadius);
  const float s = newRadius / oldRadius;
  for (Light& l : scene.lights) {
    if (l.type == LightType::Point) {
      l.position = newCentre + (l.position - oldCentre) * s;
    }
  }
  scene.camera = framedOn(current.camera, resolved.bounds, aspect);
  scene.camera.frame = false;
  result.scene = std::move(scene);
  return result;
}

Scene absoluteGltfPaths(const Scene& scene, const fs::path& base) {
  Scene out = scene;
  std::error_code ec;
  const fs::path from = fs::absolute(base, ec).lexically_normal();
  for (SceneObject& o : out.objects) {
    auto* ref = std::get_if<GltfMeshRef>(&o.mesh);
    if (ref && !fs::path(ref->path).is_absolute()) {
      ref->path = (from / ref->path).lexically_normal().string();
    }
  }
  return out;
}

Scene gltfPathsForFolder(const Scene& scene, const fs::path& folder) {
  Scene out = scene;
  std::error_code ec;
  const fs::path to = fs::absolute(folder, ec).lexically_normal();
  for (SceneObject& o : out.objects) {
    auto* ref = std::get_if<GltfMeshRef>(&o.mesh);
    if (!ref || !fs::path(ref->path).is_absolute()) {
      continue;
    }
    const fs::path relative = fs::path(ref->path).lexically_normal().lexically_relative(to);
    const bool below = !relative.empty() && *relative.begin() != "..";
    if (below) {
      ref->path = relative.generic_string();
    }
  }
  return out;
}

void applyNormalChoice(const ModelFileUi& panel, MeshLibrary& meshes) {
  GltfLoadOptions o = meshes.gltfOptions();
  o.normals = panel.flatNormals ? NormalGeneration::Flat : NormalGeneration::Smooth;
  o.smoothingAngleDeg = std::clamp(panel.smoothingAngleDeg, 0.0f, 180.0f);
  meshes.forgetGltfModels();
  meshes.setGltfOptions(o);
}

void showSelectedModel(const Scene& scene, const std::filesystem::path& base, int selectedObject, MeshLibrary& meshes,
                       ModelFileUi& panel) {
  const auto i = static_cast<std::size_t>(std::clamp(selectedObject, 0, static_cast<int>(scene.objects.size()) - 1));
  if (const auto* ref = std::get_if<GltfMeshRef>(&scene.objects[i].mesh)) {
    const ResolvedMesh& r = meshes.resolve(*ref, base);
    panel.path = (base / ref->path).lexically_normal().string();
    panel.notices = r.notices;
  } else {
    panel.path.clear();
    panel.notices.clear();
  }
}

}  // namespace lightlab

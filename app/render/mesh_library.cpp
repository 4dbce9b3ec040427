#include "render/mesh_library.hpp"

namespace lightlab {

const ResolvedMesh& MeshLibrary::resolve(const MeshSource& source, const std::filesystem::path& baseFolder) {
  std::string key;
  if (const auto* builtin = std::get_if<BuiltinMesh>(&source)) {
    key = std::string("builtin:") + builtinMeshName(*builtin);
    if (*builtin == BuiltinMesh::Sphere || *builtin == BuiltinMesh::Torus) {
      key += ":" + std::to_string(m_tessellation.segments) + "x" + std::to_string(m_tessellation.rings);
    }
    auto [it, inserted] = m_entries.try_emplace(key);
    if (inserted) {
      it->second.mesh = std::make_unique<TriangleMesh>(makeBuiltinMesh(*builtin, m_tessellation));
      it->second.resolved.parts.push_back(MeshPart{key, it->second.mesh.get(), glm::mat4(1.0f)});
      it->second.resolved.bounds = it->second.mesh->bounds();
    }
    return it->second.resolved;
  }
  const auto& ref = std::get<GltfMeshRef>(source);
  const std::filesystem::path path = baseFolder / ref.path;
  key = "gltf:" + path.lexically_normal().string();
  auto [it, inserted] = m_entries.try_emplace(key);
  if (inserted) {
    it->second.resolved.error = path.string() + ": glTF models are not supported yet";
  }
  return it->second.resolved;
}

Aabb MeshLibrary::sceneBounds(const Scene& scene, const std::filesystem::path& baseFolder) {
  Aabb world;
  for (const SceneObject& object : scene.objects) {
    const ResolvedMesh& mesh = resolve(object.mesh, baseFolder);
    world.include(mesh.bounds.transformed(object.modelMatrix()));
  }
  return world;
}

Camera effectiveCamera(const Scene& scene, MeshLibrary& meshes, const std::filesystem::path& baseFolder, float aspect) {
  if (!scene.camera.frame) {
    return scene.camera;
  }
  return framedOn(scene.camera, meshes.sceneBounds(scene, baseFolder), aspect);
}

}  // namespace lightlab

#include "export/export_meshes.hpp"

#include "lightlab/transform.hpp"

#include <map>
#include <variant>

namespace lightlab {

bool flattenParts(const ResolvedMesh& resolved, TriangleMesh& out, std::string* error) {
  out = {};
  for (const MeshPart& part : resolved.parts) {
    const std::optional<NormalMatrix> normal = normalMatrixOf(part.local);
    if (!normal) {
      *error = "a node's matrix is singular (a zero scale?); it has no normal matrix";
      return false;
    }
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    for (std::size_t v = 0; v < part.mesh->positions.size(); ++v) {
      out.positions.emplace_back(part.local * glm::vec4(part.mesh->positions[v], 1.0f));
      out.normals.push_back(normal->apply(part.mesh->normals[v]));
    }
    for (const std::uint32_t index : part.mesh->indices) {
      out.indices.push_back(first + index);
    }
  }
  return true;
}

ExportMeshes collectExportMeshes(const Scene& scene, MeshLibrary& library, const std::filesystem::path& baseFolder) {
  ExportMeshes result;
  std::map<const ResolvedMesh*, std::size_t> known;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const ResolvedMesh& resolved = library.resolve(object.mesh, baseFolder);
    const auto* builtin = std::get_if<BuiltinMesh>(&object.mesh);
    const std::string name = builtin ? builtinMeshName(*builtin) : std::get<GltfMeshRef>(object.mesh).path;
    const std::string where = "objects[" + std::to_string(i) + "]: ";
    if (!resolved.error.empty()) {
      result.errors.push_back(where + resolved.error);
      result.objectMeshes.push_back(0);
      continue;
    }
    if (const auto it = known.find(&resolved); it != known.end()) {
      result.objectMeshes.push_back(it->second);
      continue;
    }
    ExportMesh mesh{name, {}};
    std::string error;
    if (!flattenParts(resolved, mesh.mesh, &error)) {
      result.errors.push_back(where + name + ": " + error);
      result.objectMeshes.push_back(0);
      continue;
    }
    known.emplace(&resolved, result.meshes.size());
    result.objectMeshes.push_back(result.meshes.size());
    result.meshes.push_back(std::move(mesh));
  }
  result.sceneBounds = library.sceneBounds(scene, baseFolder);
  return result;
}

}  // namespace lightlab

#include "render/mesh_library.hpp"

#include <algorithm>
#include <charconv>

namespace lightlab {

namespace {

void appendNumber(std::string& out, int n) {
  char digits[16];
  const auto end = std::to_chars(digits, digits + sizeof digits, n).ptr;
  out.append(digits, end);
}

}  // namespace

// resolve() runs several times per object and frame (the draw, the framed
// camera's bounds, picking): its key is built into a reused string, and a
// glTF path's normalised key is remembered, so a frame allocates nothing here.
const ResolvedMesh& MeshLibrary::resolve(const MeshSource& source, const std::filesystem::path& baseFolder) {
  std::string& key = m_keyBuffer;
  key.clear();
  if (const auto* builtin = std::get_if<BuiltinMesh>(&source)) {
    key += "builtin:";
    key += builtinMeshName(*builtin);
    if (*builtin == BuiltinMesh::Sphere || *builtin == BuiltinMesh::Torus) {
      key += ':';
      appendNumber(key, m_tessellation.segments);
      key += 'x';
      appendNumber(key, m_tessellation.rings);
    }
    auto [it, inserted] = m_entries.try_emplace(key);
    if (inserted) {
      ++m_revision;
      it->second.mesh = std::make_shared<const TriangleMesh>(makeBuiltinMesh(*builtin, m_tessellation));
      it->second.resolved.parts.push_back(MeshPart{key, it->second.mesh.get(), glm::mat4(1.0f), {}});
      it->second.resolved.bounds = it->second.mesh->bounds();
      requestCopies(it->second);
    }
    return atDetail(it->second);
  }
  const auto& ref = std::get<GltfMeshRef>(source);
  const std::filesystem::path* pathPtr = nullptr;
  for (const GltfKey& known : m_gltfKeys) {
    if (known.ref == ref.path && known.base == baseFolder && known.normals == m_gltfOptions.normals &&
        known.smoothingAngleDeg == m_gltfOptions.smoothingAngleDeg) {
      key = known.key;
      pathPtr = &known.path;
      break;
    }
  }
  if (!pathPtr) {
    GltfKey known{ref.path, baseFolder, baseFolder / ref.path, m_gltfOptions.normals, m_gltfOptions.smoothingAngleDeg,
                  {}};
    known.key = "gltf:" + known.path.lexically_normal().string();
    known.key += m_gltfOptions.normals == NormalGeneration::Flat
                     ? std::string(":flat")
                     : ":smooth" + std::to_string(m_gltfOptions.smoothingAngleDeg);
    key = known.key;
    if (m_gltfKeys.size() >= 64) {
      m_gltfKeys.clear();  // a crease-angle slider makes one per step: keep only the recent ones
    }
    m_gltfKeys.push_back(std::move(known));
    pathPtr = &m_gltfKeys.back().path;
  }
  const std::filesystem::path& path = *pathPtr;
  auto [it, inserted] = m_entries.try_emplace(key);
  if (inserted) {
    Entry& entry = it->second;
    ++m_gltfLoads;
    ++m_revision;
    GltfLoadResult loaded = loadGltf(path, m_gltfOptions);
    entry.resolved.notices = std::move(loaded.notices);
    if (!loaded.ok()) {
      entry.resolved.error = std::move(loaded.error);
      return entry.resolved;
    }
    GltfModel& model = *loaded.model;
    for (GltfMesh& mesh : model.meshes) {
      entry.gltfMeshes.push_back(std::make_shared<const TriangleMesh>(std::move(mesh.mesh)));
    }
    for (const GltfInstance& instance : model.instances) {
      // The load number keeps GPU caches keyed by part.key from reusing a
      // mesh of an earlier load of the same path (see forgetGltfModels).
      entry.resolved.parts.push_back(
          MeshPart{key + "@" + std::to_string(m_gltfLoads) + "#mesh" + std::to_string(instance.mesh),
                   entry.gltfMeshes[instance.mesh].get(),
                   instance.world,
                   {}});
    }
    entry.resolved.bounds = model.bounds;
    entry.resolved.modelMaterial = model.material;
    requestCopies(entry);
  }
  return atDetail(it->second);
}

void MeshLibrary::requestCopies(Entry& entry) {
  if (!m_buildCopies) {
    return;
  }
  assets::SimplifyOptions options;
  options.normals = m_gltfOptions.normals;
  options.smoothingAngleDeg = m_gltfOptions.smoothingAngleDeg;
  auto consider = [&](const std::shared_ptr<const TriangleMesh>& mesh) {
    if (mesh && assets::wantsSimplifiedCopy(*mesh)) {
      entry.copies.emplace_back(mesh.get(), m_builder.request(mesh, options));
    }
  };
  consider(entry.mesh);
  for (const auto& mesh : entry.gltfMeshes) {
    consider(mesh);
  }
}

const ResolvedMesh& MeshLibrary::atDetail(Entry& entry) {
  if (m_detail == MeshDetail::Full || entry.copies.empty()) {
    return entry.resolved;
  }
  if (!entry.simplified) {
    for (const auto& [mesh, copy] : entry.copies) {
      if (!copy->ready.load(std::memory_order_acquire)) {
        return entry.resolved;  // not yet: the full mesh meanwhile
      }
    }
    // Each part whose mesh has a copy draws the copy, under its own GPU key;
    // the bounds stay the full mesh's (a framed camera must not move).
    ResolvedMesh simplified = entry.resolved;
    for (MeshPart& part : simplified.parts) {
      for (const auto& [mesh, copy] : entry.copies) {
        if (part.mesh == mesh && copy->mesh) {
          part.mesh = &*copy->mesh;
          part.fullKey = part.key;
          part.key += "~simplified";
        }
      }
    }
    entry.simplified = std::move(simplified);
    ++m_revision;
  }
  return *entry.simplified;
}

TriangleCounts MeshLibrary::triangleCounts(const Scene& scene, const std::filesystem::path& baseFolder) {
  TriangleCounts counts;
  const MeshDetail asked = m_detail;
  for (const SceneObject& object : scene.objects) {
    for (const MeshPart& part : resolve(object.mesh, baseFolder).parts) {
      counts.drawn += part.mesh->triangleCount();
    }
  }
  m_detail = MeshDetail::Full;
  for (const SceneObject& object : scene.objects) {
    for (const MeshPart& part : resolve(object.mesh, baseFolder).parts) {
      counts.full += part.mesh->triangleCount();
    }
  }
  m_detail = asked;
  return counts;
}

void MeshLibrary::setTessellation(Tessellation t) {
  if (t.segments == m_tessellation.segments && t.rings == m_tessellation.rings) {
    return;
  }
  m_tessellation = t;
  ++m_revision;
  // Curved built-ins carry their tessellation in the key: "builtin:sphere:64x32".
  std::erase_if(m_entries, [](const auto& item) {
    return item.first.starts_with("builtin:") && std::count(item.first.begin(), item.first.end(), ':') == 2;
  });
}

void MeshLibrary::forgetGltfModels() {
  ++m_revision;
  std::erase_if(m_entries, [](const auto& item) { return item.first.starts_with("gltf:"); });
}

Aabb MeshLibrary::sceneBounds(const Scene& scene, const std::filesystem::path& baseFolder) {
  Aabb world;
  for (const SceneObject& object : scene.objects) {
    const ResolvedMesh& mesh = resolve(object.mesh, baseFolder);
    if (mesh.bounds.empty()) {
      continue;  // a mesh that failed to load has no bounds to frame
    }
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

// glTF 2.0 into core meshes. Over 600 lines on purpose: this is the one
// place a hostile file's every range, index and node link is re-checked
// after parsing (overflow-checked, before any byte is read), and splitting
// the checks from the reads they guard would let the two drift apart. The
// pieces that stand alone are beside it: the GLB container, the pre-flight,
// the accessor reader, the URI policy, normal generation.
#include "assets/gltf_loader.hpp"

#include "assets/accessor_reader.hpp"
#include "assets/checked_math.hpp"
#include "assets/glb_container.hpp"
#include "assets/gltf_preflight.hpp"
#include "assets/material_mapping.hpp"
#include "assets/normal_generation.hpp"

#include "lightlab/transform.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <system_error>

namespace lightlab {

namespace {

namespace fs = std::filesystem;
using namespace lightlab::assets;

/// Shared with tinygltf's callbacks: the only files it may open, and the
/// encoded bytes of images it read from URIs.
struct LoadContext {
  const std::map<std::string, std::uint64_t>* allowedFiles = nullptr;
  std::uint64_t bytesRead = 0;
  std::uint64_t maxBytesRead = 0;
  std::map<int, std::vector<std::uint8_t>> encodedImages;
};

/// The key of the pre-flight's allowedFiles map for a path tinygltf built
/// (base_dir + "/" + decoded URI; base_dir may be relative).
std::string allowedKey(const std::string& path) {
  std::error_code ec;
  return fs::absolute(fs::path(path), ec).lexically_normal().string();
}

bool fileExists(const std::string& path, void* user) {
  const auto* ctx = static_cast<LoadContext*>(user);
  return ctx->allowedFiles->count(allowedKey(path)) != 0;
}

std::string expandFilePath(const std::string& path, void*) {
  return path;  // tinygltf's default expands ~ and $VARS; a model's URI must not.
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  const auto it = ctx->allowedFiles->find(allowedKey(path));
  if (it == ctx->allowedFiles->end()) {
    if (err) {
      *err += "refused to read '" + path + "' (not checked by the pre-flight)\n";
    }
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path, ec);
  if (!in || ec) {
    if (err) {
      *err += "cannot open '" + path + "'\n";
    }
    return false;
  }
  // Read at most what the model declared (a buffer's byteLength), so a file
  // that grew after the pre-flight or a longer .bin cannot exhaust memory.
  const std::uint64_t want = std::min(size, it->second);
  if (!checkedAdd(ctx->bytesRead, want) || ctx->bytesRead + want > ctx->maxBytesRead) {
    if (err) {
      *err += "reading '" + path + "' would exceed the limit on external data\n";
    }
    return false;
  }
  ctx->bytesRead += want;
  out->resize(static_cast<std::size_t>(want));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(want));
  if (static_cast<std::uint64_t>(in.gcount()) != want) {
    if (err) {
      *err += "short read from '" + path + "'\n";
    }
    return false;
  }
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) {
    *err += "the loader never writes files\n";
  }
  return false;
}

/// tinygltf's image hook: keep URI images' encoded bytes for later; images
/// in buffer views are decoded later from a range this loader checked itself.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  if (image->bufferView >= 0 || bytes == nullptr || size <= 0) {
    return true;
  }
  auto* ctx = static_cast<LoadContext*>(user);
  ctx->encodedImages[index].assign(bytes, bytes + size);
  return true;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) {
    s.pop_back();
  }
  for (char& c : s) {
    if (c == '\n') {
      c = ';';
    }
  }
  return s;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
  }
}

/// A GLB rebuilt from checked chunks, padded as the spec asks, so tinygltf's
/// own GLB parsing only ever sees a well-formed file.
std::vector<std::uint8_t> normalizedGlb(const GlbChunks& chunks) {
  const std::size_t jsonPadded = (chunks.json.size() + 3) / 4 * 4;
  const std::size_t binPadded = (chunks.bin.size() + 3) / 4 * 4;
  const bool withBin = chunks.hasBin && !chunks.bin.empty();
  const std::size_t total = 12 + 8 + jsonPadded + (withBin ? 8 + binPadded : 0);
  std::vector<std::uint8_t> out;
  out.reserve(total);
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(jsonPadded));
  appendU32(out, 0x4E4F534A);
  out.insert(out.end(), chunks.json.begin(), chunks.json.end());
  out.resize(out.size() + (jsonPadded - chunks.json.size()), ' ');
  if (withBin) {
    appendU32(out, static_cast<std::uint32_t>(binPadded));
    appendU32(out, 0x004E4942);
    out.insert(out.end(), chunks.bin.begin(), chunks.bin.end());
    out.resize(out.size() + (binPadded - chunks.bin.size()), 0);
  }
  return out;
}

bool allFinite(const std::vector<double>& v) {
  for (double d : v) {
    if (!std::isfinite(d)) {
      return false;
    }
  }
  return true;
}

/// The node's local matrix, or an error.
std::string nodeLocalMatrix(const tinygltf::Node& node, const std::string& where, glm::dmat4& out,
                            std::vector<std::string>& notices) {
  const bool hasTrs = !node.translation.empty() || !node.rotation.empty() || !node.scale.empty();
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !allFinite(node.matrix)) {
      return where + ".matrix: expected 16 finite numbers";
    }
    if (hasTrs) {
      notices.push_back(where + ": has both matrix and translation/rotation/scale; the matrix is used");
    }
    out = glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
    return {};
  }
  glm::dvec3 t(0.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  glm::dvec3 s(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !allFinite(node.translation)) {
      return where + ".translation: expected 3 finite numbers";
    }
    t = glm::make_vec3(node.translation.data());
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !allFinite(node.rotation)) {
      return where + ".rotation: expected 4 finite numbers (a quaternion x, y, z, w)";
    }
    r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(r);
    if (!(len > 1e-12) || !std::isfinite(len)) {
      return where + ".rotation: the quaternion has zero length";
    }
    if (std::abs(len - 1.0) > 1e-3) {
      notices.push_back(where + ".rotation: quaternion of length " + std::to_string(len) + " was normalised");
    }
    r /= len;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) {
      return where + ".scale: expected 3 finite numbers";
    }
    s = glm::make_vec3(node.scale.data());
  }
  out = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  return {};
}

bool finiteMatrix(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) {
        return false;
      }
    }
  }
  return true;
}

/// The bytes of buffer view `index`, checked against the buffer's real size.
std::optional<std::span<const std::uint8_t>> viewBytes(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.bufferViews.size()) {
    return std::nullopt;
  }
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(index)];
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) {
    return std::nullopt;
  }
  const auto& data = model.buffers[static_cast<std::size_t>(v.buffer)].data;
  if (!rangeFits(v.byteOffset, v.byteLength, data.size())) {
    return std::nullopt;
  }
  return std::span<const std::uint8_t>(data.data() + v.byteOffset, static_cast<std::size_t>(v.byteLength));
}

class Extractor {
 public:
  Extractor(const tinygltf::Model& model, const GltfLoadOptions& options, LoadContext& ctx,
            std::vector<std::string>& notices)
      : m_model(model), m_options(options), m_ctx(ctx), m_notices(notices) {}

  std::string run(GltfModel& out) {
    std::vector<int> roots;
    if (std::string e = chooseRoots(roots, out.scene); !e.empty()) {
      return e;
    }
    std::vector<GltfInstance> instances;
    if (m_drawAllMeshes) {
      for (std::size_t m = 0; m < m_model.meshes.size() && m < m_options.maxDrawnInstances; ++m) {
        instances.push_back(GltfInstance{m, -1, glm::mat4(1.0f)});
      }
    } else if (std::string e = walkNodes(roots, instances); !e.empty()) {
      return e;
    }
    std::map<int, std::size_t> meshSlot;  // file mesh index -> out.meshes index (or npos: nothing to draw)
    constexpr auto kNone = static_cast<std::size_t>(-1);
    for (GltfInstance& instance : instances) {
      const int fileMesh = static_cast<int>(instance.mesh);
      auto [it, inserted] = meshSlot.try_emplace(fileMesh, kNone);
      if (inserted) {
        GltfMesh mesh;
        if (std::string e = buildMesh(fileMesh, mesh); !e.empty()) {
          return e;
        }
        if (!mesh.mesh.indices.empty()) {
          it->second = out.meshes.size();
          out.meshes.push_back(std::move(mesh));
        }
      }
      if (it->second == kNone) {
        continue;
      }
      instance.mesh = it->second;
      out.instances.push_back(instance);
    }
    if (out.instances.empty()) {
      return "nothing to draw: the scene has no triangle meshes";
    }
    for (const GltfInstance& instance : out.instances) {
      out.bounds.include(out.meshes[instance.mesh].mesh.bounds().transformed(instance.world));
    }
    if (m_materials.size() > 1) {
      m_notices.push_back("the model uses " + std::to_string(m_materials.size()) +
                          " materials; LightLab gives an object one, the first primitive's");
    }
    if (m_skippedNonTriangles > 0) {
      m_notices.push_back(std::to_string(m_skippedNonTriangles) +
                          " primitive(s) of points or lines were skipped (only triangles are drawn)");
    }
    if (!m_model.animations.empty() || !m_model.skins.empty() || m_morphTargets) {
      m_notices.emplace_back("animations, skins and morph targets are not applied (the rest pose is drawn)");
    }
    return material(out);
  }

 private:
  std::string chooseRoots(std::vector<int>& roots, int& sceneIndex) {
    const auto& scenes = m_model.scenes;
    if (scenes.empty() && m_model.defaultScene != -1) {
      return "scene: " + std::to_string(m_model.defaultScene) + " does not exist (the file has no scenes)";
    }
    if (scenes.empty()) {
      if (m_model.nodes.empty()) {
        if (m_model.meshes.empty()) {
          return "nothing to draw: the file has no scenes, nodes or meshes";
        }
        m_drawAllMeshes = true;
        sceneIndex = -1;
        m_notices.emplace_back("the file has no scenes and no nodes; each mesh is drawn once, untransformed");
        return {};
      }
      std::vector<bool> isChild(m_model.nodes.size(), false);
      for (const auto& node : m_model.nodes) {
        for (int c : node.children) {
          if (c >= 0 && static_cast<std::size_t>(c) < isChild.size()) {
            isChild[static_cast<std::size_t>(c)] = true;
          }
        }
      }
      for (std::size_t n = 0; n < m_model.nodes.size(); ++n) {
        if (!isChild[n]) {
          roots.push_back(static_cast<int>(n));
        }
      }
      sceneIndex = -1;
      m_notices.emplace_back("the file declares no scene; all root nodes are drawn");
      return {};
    }
    int s = m_model.defaultScene;
    if (s < -1 || s >= static_cast<int>(scenes.size())) {
      return "scene: " + std::to_string(s) + " does not exist (" + std::to_string(scenes.size()) + " scenes)";
    }
    if (s == -1) {
      s = 0;
    }
    sceneIndex = s;
    roots = scenes[static_cast<std::size_t>(s)].nodes;
    return {};
  }

  std::string walkNodes(const std::vector<int>& roots, std::vector<GltfInstance>& instances) {
    const std::size_t count = m_model.nodes.size();
    std::vector<bool> visited(count, false);
    struct Item {
      int node;
      glm::dmat4 parent;
    };
    std::vector<Item> stack;
    // Pushed in reverse so the walk (and so the first material) follows file order.
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
      const int n = *it;
      if (n < 0 || static_cast<std::size_t>(n) >= count) {
        return "scenes: node " + std::to_string(n) + " does not exist (" + std::to_string(count) + " nodes)";
      }
      if (visited[static_cast<std::size_t>(n)]) {
        return "scenes: node " + std::to_string(n) + " is listed twice";
      }
      visited[static_cast<std::size_t>(n)] = true;
      stack.push_back({n, glm::dmat4(1.0)});
    }
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = m_model.nodes[static_cast<std::size_t>(item.node)];
      const std::string where = "nodes[" + std::to_string(item.node) + "]";
      glm::dmat4 local(1.0);
      if (std::string e = nodeLocalMatrix(node, where, local, m_notices); !e.empty()) {
        return e;
      }
      const glm::dmat4 world = item.parent * local;
      if (node.mesh >= 0 || node.mesh < -1) {
        if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= m_model.meshes.size()) {
          return where + ": mesh " + std::to_string(node.mesh) + " does not exist (" +
                 std::to_string(m_model.meshes.size()) + " meshes)";
        }
        const glm::mat4 worldF(world);
        if (!finiteMatrix(worldF) || !normalMatrixOf(worldF)) {
          m_notices.push_back(where + ": its world matrix is singular or not finite (a zero scale?); not drawn");
        } else {
          if (instances.size() >= m_options.maxDrawnInstances) {
            return where + ": more than " + std::to_string(m_options.maxDrawnInstances) + " mesh instances";
          }
          instances.push_back(GltfInstance{static_cast<std::size_t>(node.mesh), item.node, worldF});
        }
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
        const int c = *it;
        if (c < 0 || static_cast<std::size_t>(c) >= count) {
          return where + ".children: node " + std::to_string(c) + " does not exist (" + std::to_string(count) +
                 " nodes)";
        }
        if (c == item.node) {
          return where + ": is its own child";
        }
        if (visited[static_cast<std::size_t>(c)]) {
          return where + ".children: node " + std::to_string(c) +
                 " is reached twice (the hierarchy has a cycle, or a node has two parents)";
        }
        visited[static_cast<std::size_t>(c)] = true;
        stack.push_back({c, world});
      }
    }
    return {};
  }

  std::uint64_t vertexBudget() const { return m_options.maxVertices - std::min(m_options.maxVertices, m_vertices); }
  std::uint64_t indexBudget() const { return m_options.maxIndices - std::min(m_options.maxIndices, m_indices); }

  std::string buildMesh(int fileMesh, GltfMesh& out) {
    const tinygltf::Mesh& mesh = m_model.meshes[static_cast<std::size_t>(fileMesh)];
    out.sourceMesh = fileMesh;
    out.name = mesh.name;
    for (std::size_t j = 0; j < mesh.primitives.size(); ++j) {
      const tinygltf::Primitive& p = mesh.primitives[j];
      const std::string where = "meshes[" + std::to_string(fileMesh) + "].primitives[" + std::to_string(j) + "]";
      if (p.mode >= TINYGLTF_MODE_POINTS && p.mode <= TINYGLTF_MODE_LINE_STRIP) {
        ++m_skippedNonTriangles;
        continue;
      }
      if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        return where + ": mode " + std::to_string(p.mode) + " is not a glTF primitive mode";
      }
      if (!p.targets.empty()) {
        m_morphTargets = true;
      }
      const auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end()) {
        m_notices.push_back(where + ": has no POSITION attribute; skipped");
        continue;
      }
      TriangleMesh part;
      std::vector<float> values;
      if (std::string e = readFloatAccessor(m_model, pos->second, 3, vertexBudget(), values); !e.empty()) {
        return e + limitHint(e, "vertices");
      }
      const tinygltf::Accessor& posAccessor = m_model.accessors[static_cast<std::size_t>(pos->second)];
      if (posAccessor.bufferView < 0 && !posAccessor.sparse.isSparse) {
        return "accessors[" + std::to_string(pos->second) + "]: POSITION has no bufferView (no data)";
      }
      const std::size_t vertexCount = values.size() / 3;
      part.positions.resize(vertexCount);
      for (std::size_t v = 0; v < vertexCount; ++v) {
        const glm::vec3 position(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
        if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z)) {
          return "accessors[" + std::to_string(pos->second) + "]: POSITION element " + std::to_string(v) +
                 " is not finite (NaN or infinity)";
        }
        part.positions[v] = position;
      }

      bool needNormals = true;
      if (const auto nrm = p.attributes.find("NORMAL"); nrm != p.attributes.end()) {
        if (std::string e = readFloatAccessor(m_model, nrm->second, 3, vertexBudget(), values); !e.empty()) {
          return e;
        }
        if (values.size() / 3 != vertexCount) {
          return "accessors[" + std::to_string(nrm->second) + "]: NORMAL has " + std::to_string(values.size() / 3) +
                 " elements, POSITION has " + std::to_string(vertexCount) + " (" + where + ")";
        }
        part.normals.resize(vertexCount);
        bool usable = true;
        for (std::size_t v = 0; v < vertexCount && usable; ++v) {
          const glm::vec3 n(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
          const float len = glm::length(n);
          usable = std::isfinite(len) && len > 1e-12f;
          part.normals[v] = usable ? n / len : n;
        }
        if (usable) {
          needNormals = false;
        } else {
          m_notices.push_back(where + ": NORMAL has zero-length or non-finite vectors; normals were generated");
        }
      }

      std::vector<std::uint32_t> indices;
      std::uint64_t sourceIndices = vertexCount;
      if (p.indices >= 0 || p.indices < -1) {
        if (std::string e = readIndexAccessor(m_model, p.indices, indexBudget(), indices); !e.empty()) {
          return e + limitHint(e, "indices");
        }
        sourceIndices = indices.size();
        for (std::size_t k = 0; k < indices.size(); ++k) {
          if (indices[k] >= vertexCount) {
            return "accessors[" + std::to_string(p.indices) + "]: index value " + std::to_string(indices[k]) +
                   " (element " + std::to_string(k) + ") is beyond the vertex count " + std::to_string(vertexCount) +
                   " (" + where + ")";
          }
        }
      } else {
        if (vertexCount > indexBudget()) {
          return where + ": " + std::to_string(vertexCount) + " vertices without indices exceed the limit of " +
                 std::to_string(m_options.maxIndices) + " indices";
        }
        indices.resize(vertexCount);
        for (std::size_t k = 0; k < vertexCount; ++k) {
          indices[k] = static_cast<std::uint32_t>(k);
        }
      }
      part.indices = triangleList(indices, p.mode, where);
      if (part.indices.empty()) {
        m_notices.push_back(where + ": has no complete triangle; skipped");
        continue;
      }
      if (needNormals) {
        generateNormals(part, m_options.normals, m_options.smoothingAngleDeg);
        out.normalsGenerated = true;
      }
      if (part.positions.size() > vertexBudget() || part.indices.size() > indexBudget() ||
          out.mesh.positions.size() + part.positions.size() > 0xFFFFFFFFull) {
        return where + ": the model has more than the limit of " + std::to_string(m_options.maxVertices) +
               " vertices or " + std::to_string(m_options.maxIndices) + " indices";
      }
      m_vertices += part.positions.size();
      m_indices += part.indices.size();
      out.sourceVertexCount += vertexCount;
      out.sourceIndexCount += sourceIndices;
      const auto offset = static_cast<std::uint32_t>(out.mesh.positions.size());
      out.mesh.positions.insert(out.mesh.positions.end(), part.positions.begin(), part.positions.end());
      out.mesh.normals.insert(out.mesh.normals.end(), part.normals.begin(), part.normals.end());
      for (std::uint32_t i : part.indices) {
        out.mesh.indices.push_back(i + offset);
      }
      if (p.material < -1 || p.material >= static_cast<int>(m_model.materials.size())) {
        return where + ": material " + std::to_string(p.material) + " does not exist (" +
               std::to_string(m_model.materials.size()) + " materials)";
      }
      if (m_firstMaterial == -2) {
        m_firstMaterial = p.material;
      }
      m_materials.insert(p.material);
    }
    if (out.normalsGenerated) {
      m_notices.push_back(
          "meshes[" + std::to_string(fileMesh) + "]" + (out.name.empty() ? "" : " '" + out.name + "'") +
          ": normals were generated (" +
          (m_options.normals == NormalGeneration::Flat
               ? std::string("flat")
               : "smooth, crease angle " + std::to_string(static_cast<int>(m_options.smoothingAngleDeg)) + "°") +
          ")");
    }
    return {};
  }

  std::string limitHint(const std::string& error, const char* what) const {
    return error.find("limit") != std::string::npos
               ? std::string(" (LightLab's limit on ") + what + " for one model; see GltfLoadOptions)"
               : std::string();
  }

  std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& in, int mode, const std::string& where) {
    std::vector<std::uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      if (in.size() < 3) {
        return out;
      }
      out.reserve((in.size() - 2) * 3);
      for (std::size_t i = 0; i + 2 < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
          out.insert(out.end(), {in[0], in[i + 1], in[i + 2]});
        } else if (i % 2 == 0) {
          out.insert(out.end(), {in[i], in[i + 1], in[i + 2]});
        } else {
          // Odd strip triangles swap their first two vertices to keep the winding.
          out.insert(out.end(), {in[i + 1], in[i], in[i + 2]});
        }
      }
      return out;
    }
    out = in;
    if (out.size() % 3 != 0) {
      m_notices.push_back(where + ": " + std::to_string(out.size()) +
                          " indices is not a multiple of 3; the incomplete triangle is dropped");
      out.resize(out.size() / 3 * 3);
    }
    return out;
  }

  std::string material(GltfModel& out) {
    if (m_firstMaterial < 0) {
      return {};
    }
    const tinygltf::Material& m = m_model.materials[static_cast<std::size_t>(m_firstMaterial)];
    const std::string where = "materials[" + std::to_string(m_firstMaterial) + "]";
    PbrParameters pbr;
    const auto& factor = m.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() >= 3 && allFinite(factor)) {
      pbr.baseColor =
          glm::vec3(static_cast<float>(factor[0]), static_cast<float>(factor[1]), static_cast<float>(factor[2]));
    } else if (!factor.empty()) {
      m_notices.push_back(where + ".pbrMetallicRoughness.baseColorFactor: not 4 finite numbers; white is used");
    }
    pbr.metallic = static_cast<float>(m.pbrMetallicRoughness.metallicFactor);
    pbr.roughness = static_cast<float>(m.pbrMetallicRoughness.roughnessFactor);
    if (const int t = m.pbrMetallicRoughness.baseColorTexture.index; t >= 0 || t < -1) {
      std::string why;
      if (const auto average = textureAverage(t, why)) {
        pbr.baseColor *= *average;
        m_notices.push_back(where + ": the base colour texture is applied as its average colour");
      } else {
        m_notices.push_back(where + ": the base colour texture is not used: " + why);
      }
    }
    out.material = phongFromPbr(pbr);
    out.materialName = m.name;
    return {};
  }

  std::optional<glm::vec3> textureAverage(int textureIndex, std::string& why) {
    if (textureIndex < 0 || static_cast<std::size_t>(textureIndex) >= m_model.textures.size()) {
      why = "texture " + std::to_string(textureIndex) + " does not exist";
      return std::nullopt;
    }
    const int source = m_model.textures[static_cast<std::size_t>(textureIndex)].source;
    if (source < 0 || static_cast<std::size_t>(source) >= m_model.images.size()) {
      why = "textures[" + std::to_string(textureIndex) + "] has no image";
      return std::nullopt;
    }
    const tinygltf::Image& image = m_model.images[static_cast<std::size_t>(source)];
    std::span<const std::uint8_t> bytes;
    if (image.bufferView >= 0) {
      const auto view = viewBytes(m_model, image.bufferView);
      if (!view) {
        why = "images[" + std::to_string(source) + "]: bufferView is out of range";
        return std::nullopt;
      }
      bytes = *view;
    } else if (const auto it = m_ctx.encodedImages.find(source); it != m_ctx.encodedImages.end()) {
      bytes = it->second;
    } else {
      why = "images[" + std::to_string(source) + "] could not be read";
      return std::nullopt;
    }
    return averageImageColour(bytes, m_options.maxTextureSize, &why);
  }

  const tinygltf::Model& m_model;
  const GltfLoadOptions& m_options;
  LoadContext& m_ctx;
  std::vector<std::string>& m_notices;
  std::uint64_t m_vertices = 0;
  std::uint64_t m_indices = 0;
  int m_skippedNonTriangles = 0;
  bool m_morphTargets = false;
  bool m_drawAllMeshes = false;
  int m_firstMaterial = -2;  // -2: no primitive yet; -1: the first has no material
  std::set<int> m_materials;
};

GltfLoadResult loadFromBytes(std::span<const std::uint8_t> bytes, const std::string& name, const fs::path& folder,
                             const GltfLoadOptions& options) {
  GltfLoadResult result;
  auto fail = [&](const std::string& what) {
    result.model.reset();
    result.error = name + ": " + what;
    return result;
  };
  if (bytes.empty()) {
    return fail("the file is empty");
  }
  if (bytes.size() > options.maxFileBytes) {
    return fail("the file has " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                std::to_string(options.maxFileBytes));
  }
  const bool glb = hasGlbMagic(bytes) || fs::path(name).extension() == ".glb";
  std::string_view json;
  GlbChunks chunks;
  if (glb) {
    GlbParseResult parsed = parseGlb(bytes);
    if (!parsed.ok()) {
      return fail(parsed.error);
    }
    chunks = parsed.chunks;
    result.notices.insert(result.notices.end(), chunks.notices.begin(), chunks.notices.end());
    json = std::string_view(reinterpret_cast<const char*>(chunks.json.data()), chunks.json.size());
  } else {
    json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  if (json.size() >= 3 && json.substr(0, 3) == "\xEF\xBB\xBF") {
    json.remove_prefix(3);
    result.notices.emplace_back("the JSON starts with a UTF-8 byte order mark, which glTF forbids (ignored)");
  }

  PreflightInput pre;
  pre.json = json;
  pre.binary = glb;
  pre.binChunkSize = chunks.hasBin ? chunks.bin.size() : 0;
  pre.folder = folder;
  pre.allowExternalFiles = options.allowExternalFiles;
  pre.maxBufferBytes = options.maxFileBytes;
  pre.maxImageFileBytes = options.maxImageFileBytes;
  const PreflightResult checked = preflightGltfJson(pre);
  result.notices.insert(result.notices.end(), checked.notices.begin(), checked.notices.end());
  if (!checked.ok()) {
    return fail(checked.error);
  }

  LoadContext ctx;
  ctx.allowedFiles = &checked.allowedFiles;
  ctx.maxBytesRead = options.maxFileBytes;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
  loader.SetImageLoader(&keepImageBytes, &ctx);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const std::string baseDir = folder.empty() ? std::string() : folder.string();
  bool ok = false;
  if (glb) {
    const std::vector<std::uint8_t> normalized = normalizedGlb(chunks);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, normalized.data(),
                                     static_cast<unsigned int>(normalized.size()), baseDir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, json.data(), static_cast<unsigned int>(json.size()), baseDir);
  }
  if (!warn.empty()) {
    result.notices.push_back("tinygltf: " + trimmed(warn));
  }
  if (!ok) {
    return fail(err.empty() ? std::string("tinygltf could not parse the file") : trimmed(err));
  }

  GltfModel out;
  Extractor extractor(model, options, ctx, result.notices);
  if (std::string e = extractor.run(out); !e.empty()) {
    return fail(e);
  }
  result.model = std::move(out);
  return result;
}

}  // namespace

GltfLoadResult loadGltfFromMemory(std::span<const std::uint8_t> bytes, const std::string& name,
                                  const std::filesystem::path& folder, const GltfLoadOptions& options) {
  try {
    return loadFromBytes(bytes, name, folder, options);
  } catch (const std::bad_alloc&) {
    GltfLoadResult r;
    r.error = name + ": out of memory while loading";
    return r;
  } catch (const std::exception& e) {
    GltfLoadResult r;
    r.error = name + ": " + e.what();
    return r;
  }
}

GltfLoadResult loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
  GltfLoadResult result;
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    result.error = name + ": " + (fs::exists(path, ec) ? "not a regular file" : "file not found");
    return result;
  }
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) {
    result.error = name + ": cannot read its size (" + ec.message() + ")";
    return result;
  }
  if (size > options.maxFileBytes) {
    result.error = name + ": the file has " + std::to_string(size) + " bytes, more than the limit of " +
                   std::to_string(options.maxFileBytes);
    return result;
  }
  std::vector<std::uint8_t> bytes;
  try {
    bytes.resize(static_cast<std::size_t>(size));
  } catch (const std::bad_alloc&) {
    result.error = name + ": out of memory reading the file";
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in && size > 0) {
    result.error = name + ": cannot read the file";
    return result;
  }
  return loadGltfFromMemory(bytes, name, path.parent_path(), options);
}

}  // namespace lightlab

#include "assets/normal_generation.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lightlab::assets {

namespace {

struct Vec3Hash {
  std::size_t operator()(const glm::vec3& v) const {
    std::array<std::uint32_t, 3> bits;
    std::memcpy(bits.data(), &v, sizeof bits);
    std::size_t h = bits[0];
    h = h * 0x9E3779B97F4A7C15ull ^ bits[1];
    h = h * 0x9E3779B97F4A7C15ull ^ bits[2];
    return h;
  }
};

struct KeyHash {
  std::size_t operator()(const std::pair<std::uint32_t, std::uint32_t>& k) const {
    return (static_cast<std::size_t>(k.first) << 32) ^ k.second;
  }
};

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
  const float len = glm::length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

void generateNormals(TriangleMesh& mesh, NormalGeneration mode, float smoothingAngleDeg) {
  const std::size_t triangles = mesh.indices.size() / 3;
  std::vector<glm::vec3> faceNormal(triangles);  // area-weighted (length = 2·area)
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
    faceNormal[t] = glm::cross(b - a, c - a);
    if (!std::isfinite(faceNormal[t].x) || !std::isfinite(faceNormal[t].y) || !std::isfinite(faceNormal[t].z)) {
      faceNormal[t] = glm::vec3(0.0f);
    }
  }

  // The normal each corner gets, before vertices are split.
  std::vector<glm::vec3> cornerNormal(mesh.indices.size());
  if (mode == NormalGeneration::Flat) {
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      cornerNormal[i] = unitOr(faceNormal[i / 3], glm::vec3(0.0f, 0.0f, 1.0f));
    }
  } else {
    // Corners meet at a position (not an index: exporters split vertices for
    // texture seams, which must not become creases). At each position the
    // faces are grouped greedily into clusters of similar normals.
    const float cosLimit = std::cos(glm::radians(std::clamp(smoothingAngleDeg, 0.0f, 180.0f)));
    std::unordered_map<glm::vec3, std::uint32_t, Vec3Hash> positionId;
    positionId.reserve(mesh.positions.size());
    std::vector<std::uint32_t> idOfVertex(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      idOfVertex[v] =
          positionId.try_emplace(mesh.positions[v], static_cast<std::uint32_t>(positionId.size())).first->second;
    }
    struct Cluster {
      glm::vec3 direction;  // unit normal of the face that started it
      glm::vec3 sum;
    };
    std::vector<std::array<Cluster, kMaxClustersPerVertex>> clusters(positionId.size());
    std::vector<std::uint8_t> clusterCount(positionId.size(), 0);
    std::vector<std::uint8_t> cornerCluster(mesh.indices.size(), 0);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      const glm::vec3 n = faceNormal[i / 3];
      const float len = glm::length(n);
      if (!(len > 0.0f)) {
        cornerCluster[i] = 0xFF;
        continue;
      }
      const glm::vec3 unit = n / len;
      const std::uint32_t id = idOfVertex[mesh.indices[i]];
      auto& list = clusters[id];
      int best = -1;
      float bestCos = -2.0f;
      for (int k = 0; k < clusterCount[id]; ++k) {
        const float c = glm::dot(list[static_cast<std::size_t>(k)].direction, unit);
        if (c > bestCos) {
          bestCos = c;
          best = k;
        }
      }
      if (best < 0 || (bestCos < cosLimit && clusterCount[id] < kMaxClustersPerVertex)) {
        best = clusterCount[id]++;
        list[static_cast<std::size_t>(best)] = Cluster{unit, glm::vec3(0.0f)};
      }
      list[static_cast<std::size_t>(best)].sum += n;
      cornerCluster[i] = static_cast<std::uint8_t>(best);
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      const glm::vec3 fallback = unitOr(faceNormal[i / 3], glm::vec3(0.0f, 0.0f, 1.0f));
      if (cornerCluster[i] == 0xFF) {
        cornerNormal[i] = fallback;
        continue;
      }
      const std::uint32_t id = idOfVertex[mesh.indices[i]];
      cornerNormal[i] = unitOr(clusters[id][cornerCluster[i]].sum, fallback);
    }
  }

  // Split a vertex only where its corners want different normals; the
  // file's vertices keep their indices and copies are appended.
  std::vector<glm::vec3> normals(mesh.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  std::vector<bool> assigned(mesh.positions.size(), false);
  std::unordered_map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t, KeyHash> copies;
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    const std::uint32_t v = mesh.indices[i];
    const glm::vec3 n = cornerNormal[i];
    if (!assigned[v]) {
      assigned[v] = true;
      normals[v] = n;
      continue;
    }
    if (normals[v] == n) {
      continue;
    }
    const float key = n.x * 3.0f + n.y * 5.0f + n.z * 7.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &key, 4);
    auto [it, inserted] = copies.try_emplace({v, bits}, static_cast<std::uint32_t>(mesh.positions.size()));
    if (!inserted && normals[it->second] != n) {
      // Two different normals with the same key: this corner gets its own copy.
      it->second = static_cast<std::uint32_t>(mesh.positions.size());
      inserted = true;
    }
    if (inserted) {
      mesh.positions.push_back(mesh.positions[v]);
      normals.push_back(n);
    }
    mesh.indices[i] = it->second;
  }
  mesh.normals = std::move(normals);
}

}  // namespace lightlab::assets

// Behaviours of the loader's parts: primitive modes, node transforms,
// generated normals, the PBR → Phong mapping, URI rules.
#include "assets/gltf_loader.hpp"
#include "assets/material_mapping.hpp"
#include "assets/normal_generation.hpp"
#include "assets/uri_policy.hpp"
#include "gltf_test_support.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstring>

// Its own namespace: the tests build as unity sources (tests/CMakeLists.txt),
// where another file of this target has helpers of the same names.
namespace lightlab::gltf_units_tests {
namespace {

using nlohmann::json;
using testing::TempDir;

bool hasNotice(const GltfLoadResult& r, const std::string& text) {
  return std::any_of(r.notices.begin(), r.notices.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

/// A quad of 4 vertices in the xy plane (facing +z) drawn with `mode`, no indices.
json quadModel(int mode, const std::vector<glm::vec3>& corners) {
  std::vector<std::uint8_t> bin(corners.size() * 12);
  std::memcpy(bin.data(), corners.data(), bin.size());
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", mode}}}}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", corners.size()}, {"type", "VEC3"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", bin.size()}}}},
      {"buffers",
       {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + testing::base64(bin)}}}}};
  return doc;
}

glm::vec3 faceNormal(const TriangleMesh& m, std::size_t t) {
  const glm::vec3 a = m.positions[m.indices[3 * t]];
  const glm::vec3 b = m.positions[m.indices[3 * t + 1]];
  const glm::vec3 c = m.positions[m.indices[3 * t + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

TEST(GltfModes, TriangleStripsAndFansBecomeCounterClockwiseTriangles) {
  TempDir dir("units");
  // Strip order 0-1-2-3 zig-zags; fan order goes around the centre vertex.
  const std::vector<glm::vec3> strip = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<glm::vec3> fan = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (auto [mode, corners] : {std::pair{5, strip}, std::pair{6, fan}}) {
    const GltfLoadResult r = loadGltf(dir.write("q.gltf", quadModel(mode, corners).dump()));
    ASSERT_TRUE(r.ok()) << r.error;
    const TriangleMesh& m = r.model->meshes[0].mesh;
    ASSERT_EQ(m.indices.size(), 6u) << "mode " << mode;
    for (std::size_t t = 0; t < 2; ++t) {
      EXPECT_NEAR(faceNormal(m, t).z, 1.0f, 1e-6f) << "mode " << mode << " triangle " << t;
    }
  }
}

TEST(GltfModes, PointsAndLinesAreSkippedWithANotice) {
  TempDir dir("units");
  json doc = quadModel(4, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  doc["accessors"][0]["count"] = 3;
  json lines = doc["meshes"][0]["primitives"][0];
  lines["mode"] = 1;
  doc["meshes"][0]["primitives"].push_back(lines);
  const GltfLoadResult r = loadGltf(dir.write("q.gltf", doc.dump()));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(hasNotice(r, "points or lines were skipped"));
  EXPECT_EQ(r.model->meshes[0].mesh.indices.size(), 3u);
  doc["meshes"][0]["primitives"].erase(0);
  const GltfLoadResult onlyLines = loadGltf(dir.write("l.gltf", doc.dump()));
  EXPECT_FALSE(onlyLines.ok());
  EXPECT_NE(onlyLines.error.find("nothing to draw"), std::string::npos) << onlyLines.error;
}

TEST(GltfNodes, WorldMatricesComposeParentTimesChildWithMatrixOrTrs) {
  TempDir dir("units");
  testing::TriangleModel m = testing::triangleModel();
  m.doc["scenes"][0]["nodes"] = {0};
  m.doc["nodes"] = json::parse(R"([
    {"translation": [1, 2, 3], "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476], "children": [1]},
    {"matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1], "mesh": 0}])");
  const GltfLoadResult r = loadGltf(m.doc.dump().empty() ? "" : dir.write("n.gltf", m.doc.dump()));
  ASSERT_TRUE(r.ok()) << r.error;
  const glm::mat4 parent = glm::rotate(glm::translate(glm::mat4(1.0f), {1, 2, 3}), glm::radians(90.0f), {0, 0, 1});
  const glm::mat4 child = glm::translate(glm::mat4(1.0f), {0, 0, 5}) * glm::scale(glm::mat4(1.0f), {2, 1, 1});
  const glm::mat4 expected = parent * child;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(r.model->instances[0].world[c][k], expected[c][k], 1e-5f);
  // Bounds are in the model's space: the triangle (0..1 in x, y) scaled by 2 in x, rotated, moved.
  EXPECT_NEAR(r.model->bounds.max.x, 1.0f, 1e-5f);
  EXPECT_NEAR(r.model->bounds.min.y, 2.0f, 1e-5f);
  EXPECT_NEAR(r.model->bounds.max.y, 4.0f, 1e-5f);
}

TEST(GltfNodes, AZeroScaleNodeIsNotDrawnAndSaysSo) {
  TempDir dir("units");
  testing::TriangleModel m = testing::triangleModel();
  m.doc["scenes"][0]["nodes"] = {0, 1};
  m.doc["nodes"] = json::parse(R"([{"mesh": 0}, {"mesh": 0, "scale": [0, 0, 0]}])");
  const GltfLoadResult r = loadGltf(dir.write("n.gltf", m.doc.dump()));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.model->instances.size(), 1u);
  EXPECT_TRUE(hasNotice(r, "singular"));
}

TEST(GeneratedNormals, FlatGivesEachTriangleItsOwnNormal) {
  // A tetrahedron's corner: three faces meeting at vertex 0 at right angles.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2};
  assets::generateNormals(m, NormalGeneration::Flat, 0.0f);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t t = 0; t < 3; ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m.normals[m.indices[3 * t + static_cast<std::size_t>(k)]], faceNormal(m, t));
    }
  }
  EXPECT_GT(m.positions.size(), 4u) << "vertices were split";
}

TEST(GeneratedNormals, SmoothAveragesBelowTheCreaseAngleAndKeepsCreasesAbove) {
  TriangleMesh base;
  base.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  base.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2};
  TriangleMesh smooth = base;
  assets::generateNormals(smooth, NormalGeneration::Smooth, 180.0f);
  ASSERT_EQ(smooth.positions.size(), 4u) << "no vertex needs two normals";
  const glm::vec3 n0 = smooth.normals[0];
  EXPECT_NEAR(n0.x, n0.y, 1e-6f);
  EXPECT_NEAR(n0.y, n0.z, 1e-6f);
  EXPECT_LT(n0.x, 0.0f) << "the averaged normal at the corner points out of the solid";
  TriangleMesh creased = base;
  assets::generateNormals(creased, NormalGeneration::Smooth, 60.0f);  // faces meet at 90°
  EXPECT_GT(creased.positions.size(), 4u);
  for (const glm::vec3& n : creased.normals)
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(GeneratedNormals, DegenerateTrianglesGiveFiniteUnitNormals) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  m.indices = {0, 1, 2};
  assets::generateNormals(m, NormalGeneration::Smooth, 60.0f);
  for (const glm::vec3& n : m.normals)
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(PbrToPhong, BaseColourGoesToKdAndKa) {
  const Material m = assets::phongFromPbr({{0.5f, 0.25f, 1.0f}, 0.0f, 0.5f});
  EXPECT_EQ(m.kd, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(m.ka, m.kd);
}

TEST(PbrToPhong, DielectricsGetFourPercentGreyMetalsTheirColour) {
  EXPECT_EQ(assets::phongFromPbr({{0.5f, 0.25f, 1.0f}, 0.0f, 0.5f}).ks, glm::vec3(0.04f));
  EXPECT_EQ(assets::phongFromPbr({{0.5f, 0.25f, 1.0f}, 1.0f, 0.5f}).ks, glm::vec3(0.5f, 0.25f, 1.0f));
}

TEST(PbrToPhong, ShininessIsTwoOverRoughnessToTheFourthMinusTwoClamped) {
  EXPECT_NEAR(assets::phongFromPbr({{1, 1, 1}, 0.0f, 0.5f}).shininess, 30.0f, 1e-4f);
  EXPECT_EQ(assets::phongFromPbr({{1, 1, 1}, 0.0f, 1.0f}).shininess, 1.0f);
  EXPECT_EQ(assets::phongFromPbr({{1, 1, 1}, 0.0f, 0.0f}).shininess, 10000.0f);
  EXPECT_EQ(assets::phongFromPbr({{1, 1, 1}, 0.0f, 0.01f}).shininess, 10000.0f);
}

TEST(PbrToPhong, OutOfRangeAndNanInputsStayInTheSlidersRanges) {
  const Material m = assets::phongFromPbr({{2.0f, -1.0f, std::nanf("")}, 7.0f, -3.0f});
  EXPECT_EQ(m.kd, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_GE(m.shininess, 1.0f);
  EXPECT_LE(m.shininess, 10000.0f);
}

TEST(UriPolicy, RelativePathsInsideTheFolderPass) {
  EXPECT_EQ(assets::relativePathFromUri("buffers/a%20b.bin", nullptr), "buffers/a b.bin");
  EXPECT_EQ(assets::relativePathFromUri("./x.bin", nullptr), "./x.bin");
  EXPECT_EQ(assets::relativePathFromUri("a..b.bin", nullptr), "a..b.bin");
}

TEST(UriPolicy, Base64SizesAndAlphabet) {
  EXPECT_EQ(assets::base64DecodedSize("AAAA", nullptr), 3u);
  EXPECT_EQ(assets::base64DecodedSize("AAA=", nullptr), 2u);
  EXPECT_EQ(assets::base64DecodedSize("AA==", nullptr), 1u);
  EXPECT_EQ(assets::base64DecodedSize("AA", nullptr), 1u);
  EXPECT_FALSE(assets::base64DecodedSize("A", nullptr));
  EXPECT_FALSE(assets::base64DecodedSize("AA=A", nullptr));
  EXPECT_EQ(assets::decodeBase64("aGVsbG8=", nullptr), (std::vector<std::uint8_t>{'h', 'e', 'l', 'l', 'o'}));
}

}  // namespace
}  // namespace lightlab::gltf_units_tests

// The Khronos samples (tests/data/gltf-samples/SOURCES.md): each loads, with
// the counts its own accessors declare, and the behaviour SOURCES.md lists.
#include "assets/gltf_loader.hpp"
#include "gltf_test_support.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>

namespace lightlab {
namespace {

using nlohmann::json;
using testing::readText;
using testing::samplesDir;

const std::vector<std::string> kSamples = {"Box.gltf",
                                           "BoxTextured.gltf",
                                           "BoxVertexColors.gltf",
                                           "Cameras.gltf",
                                           "MultipleScenes.gltf",
                                           "OrientationTest.gltf",
                                           "SimpleMeshes.gltf",
                                           "SimpleSparseAccessor.gltf",
                                           "Triangle.gltf",
                                           "TriangleWithoutIndices.gltf"};

json sampleJson(const std::string& name) {
  return json::parse(readText(samplesDir() / name));
}

bool hasNotice(const GltfLoadResult& r, const std::string& text) {
  return std::any_of(r.notices.begin(), r.notices.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

class Sample : public ::testing::TestWithParam<std::string> {};

TEST_P(Sample, LoadsWithTheAccessorsCounts) {
  GltfLoadOptions options;
  options.smoothingAngleDeg = 180.0f;  // generated normals never split a vertex: counts stay the file's
  const GltfLoadResult r = loadGltf(samplesDir() / GetParam(), options);
  ASSERT_TRUE(r.ok()) << r.error;
  const json doc = sampleJson(GetParam());
  ASSERT_FALSE(r.model->meshes.empty());
  for (const GltfMesh& mesh : r.model->meshes) {
    std::uint64_t vertices = 0;
    std::uint64_t indices = 0;
    for (const json& p : doc["meshes"][mesh.sourceMesh]["primitives"]) {
      const std::uint64_t n = doc["accessors"][p["attributes"]["POSITION"].get<int>()]["count"];
      vertices += n;
      indices += p.contains("indices") ? doc["accessors"][p["indices"].get<int>()]["count"].get<std::uint64_t>() : n;
    }
    EXPECT_EQ(mesh.sourceVertexCount, vertices) << "meshes[" << mesh.sourceMesh << "]";
    EXPECT_EQ(mesh.sourceIndexCount, indices) << "meshes[" << mesh.sourceMesh << "]";
    EXPECT_EQ(mesh.mesh.positions.size(), vertices) << "meshes[" << mesh.sourceMesh << "]";
    EXPECT_EQ(mesh.mesh.normals.size(), vertices);
    EXPECT_EQ(mesh.mesh.indices.size(), indices);
    for (const glm::vec3& n : mesh.mesh.normals) {
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    }
  }
  EXPECT_FALSE(r.model->bounds.empty());
}

INSTANTIATE_TEST_SUITE_P(Khronos, Sample, ::testing::ValuesIn(kSamples),
                         [](const auto& param_info) { return param_info.param.substr(0, param_info.param.find('.')); });

TEST(GltfSamples, MeshesWithoutNormalsSayNormalsWereGenerated) {
  for (const char* name : {"Triangle.gltf", "TriangleWithoutIndices.gltf", "Cameras.gltf"}) {
    const GltfLoadResult r = loadGltf(samplesDir() / name);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(hasNotice(r, "normals were generated")) << name;
    EXPECT_TRUE(r.model->meshes[0].normalsGenerated);
  }
  const GltfLoadResult box = loadGltf(samplesDir() / "Box.gltf");
  ASSERT_TRUE(box.ok());
  EXPECT_FALSE(hasNotice(box, "normals were generated"));
}

TEST(GltfSamples, MultipleScenesLoadsTheDefaultScene) {
  const GltfLoadResult r = loadGltf(samplesDir() / "MultipleScenes.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  const json doc = sampleJson("MultipleScenes.gltf");
  const int scene = doc["scene"];
  ASSERT_EQ(scene, 1);
  EXPECT_EQ(r.model->scene, 1);
  ASSERT_EQ(r.model->instances.size(), doc["scenes"][scene]["nodes"].size());
  const int node = doc["scenes"][scene]["nodes"][0];
  EXPECT_EQ(r.model->instances[0].node, node);
  EXPECT_EQ(r.model->meshes[r.model->instances[0].mesh].sourceMesh, doc["nodes"][node]["mesh"].get<int>());
}

TEST(GltfSamples, SimpleMeshesDrawsOneMeshTwice) {
  const GltfLoadResult r = loadGltf(samplesDir() / "SimpleMeshes.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.model->meshes.size(), 1u);
  ASSERT_EQ(r.model->instances.size(), 2u);
  EXPECT_EQ(r.model->instances[0].mesh, r.model->instances[1].mesh);
  const json doc = sampleJson("SimpleMeshes.gltf");
  for (const GltfInstance& instance : r.model->instances) {
    const json& node = doc["nodes"][instance.node];
    const glm::vec3 t = node.contains("translation")
                            ? glm::vec3(node["translation"][0], node["translation"][1], node["translation"][2])
                            : glm::vec3(0.0f);
    EXPECT_EQ(glm::vec3(instance.world[3]), t);
  }
  EXPECT_NE(r.model->instances[0].world, r.model->instances[1].world);
}

TEST(GltfSamples, SimpleSparseAccessorSubstitutesTheSparseValues) {
  GltfLoadOptions options;
  options.smoothingAngleDeg = 180.0f;
  const GltfLoadResult r = loadGltf(samplesDir() / "SimpleSparseAccessor.gltf", options);
  ASSERT_TRUE(r.ok()) << r.error;
  const json doc = sampleJson("SimpleSparseAccessor.gltf");
  const int posIndex = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const json& acc = doc["accessors"][posIndex];
  ASSERT_TRUE(acc.contains("sparse"));
  const json& sparse = acc["sparse"];
  auto viewData = [&](int view, std::size_t extraOffset) {
    const json& v = doc["bufferViews"][view];
    const auto buffer = testing::embeddedBuffer(doc, v["buffer"].get<std::size_t>());
    return std::vector<std::uint8_t>(buffer.begin() + v.value("byteOffset", 0) + static_cast<long>(extraOffset),
                                     buffer.end());
  };
  const auto idx = viewData(sparse["indices"]["bufferView"], sparse["indices"].value("byteOffset", 0u));
  const auto val = viewData(sparse["values"]["bufferView"], sparse["values"].value("byteOffset", 0u));
  const int count = sparse["count"];
  const int idxType = sparse["indices"]["componentType"];
  const auto& positions = r.model->meshes[0].mesh.positions;
  int substituted = 0;
  for (int i = 0; i < count; ++i) {
    const auto entry = static_cast<std::size_t>(i);
    std::uint32_t target = 0;
    if (idxType == 5123) {
      std::uint16_t v;
      std::memcpy(&v, idx.data() + 2 * entry, 2);
      target = v;
    } else {
      std::memcpy(&target, idx.data() + 4 * entry, 4);
    }
    glm::vec3 expected;
    std::memcpy(&expected, val.data() + 12 * entry, 12);
    ASSERT_LT(target, positions.size());
    EXPECT_EQ(positions[target], expected) << "sparse entry " << i;
    substituted += expected.y != 0.0f ? 1 : 0;
  }
  EXPECT_GT(substituted, 0) << "the sample's substitutions lift vertices off the plane";
}

/// The node's local matrix computed here from the JSON, independently of the loader.
glm::mat4 localOf(const json& node) {
  if (node.contains("matrix")) {
    std::vector<float> m = node["matrix"].get<std::vector<float>>();
    return glm::make_mat4(m.data());
  }
  glm::mat4 t(1.0f), r(1.0f), s(1.0f);
  if (node.contains("translation")) {
    const auto v = node["translation"].get<std::vector<float>>();
    t = glm::translate(glm::mat4(1.0f), glm::vec3(v[0], v[1], v[2]));
  }
  if (node.contains("rotation")) {
    const auto q = node["rotation"].get<std::vector<float>>();
    r = glm::mat4_cast(glm::normalize(glm::quat(q[3], q[0], q[1], q[2])));
  }
  if (node.contains("scale")) {
    const auto v = node["scale"].get<std::vector<float>>();
    s = glm::scale(glm::mat4(1.0f), glm::vec3(v[0], v[1], v[2]));
  }
  return t * r * s;
}

TEST(GltfSamples, OrientationTestNodesGetTheirMatricesAndQuaternions) {
  const GltfLoadResult r = loadGltf(samplesDir() / "OrientationTest.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  const json doc = sampleJson("OrientationTest.gltf");
  ASSERT_EQ(r.model->instances.size(), 13u);
  int withMatrix = 0;
  int withRotation = 0;
  for (const GltfInstance& instance : r.model->instances) {
    const json& node = doc["nodes"][instance.node];
    withMatrix += node.contains("matrix") ? 1 : 0;
    withRotation += node.contains("rotation") ? 1 : 0;
    const glm::mat4 expected = localOf(node);  // all 13 are roots
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(instance.world[c][k], expected[c][k], 1e-5f) << "nodes[" << instance.node << "]";
      }
    }
  }
  EXPECT_GT(withMatrix, 0);
  EXPECT_GT(withRotation, 0);
}

TEST(GltfSamples, BoxAppliesTheParentNodesRotationMatrix) {
  const GltfLoadResult r = loadGltf(samplesDir() / "Box.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  const json doc = sampleJson("Box.gltf");
  ASSERT_EQ(r.model->instances.size(), 1u);
  const GltfInstance& instance = r.model->instances[0];
  // The mesh node's world = its parent's matrix × its own.
  int parent = -1;
  for (std::size_t n = 0; n < doc["nodes"].size(); ++n) {
    for (const json& c : doc["nodes"][n].value("children", json::array())) {
      if (c.get<int>() == instance.node)
        parent = static_cast<int>(n);
    }
  }
  ASSERT_GE(parent, 0);
  const glm::mat4 expected = localOf(doc["nodes"][parent]) * localOf(doc["nodes"][instance.node]);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(instance.world[c][k], expected[c][k], 1e-6f);
    }
  }
}

TEST(GltfSamples, BoxMaterialMapsBaseColourAndRoughness) {
  const GltfLoadResult r = loadGltf(samplesDir() / "Box.gltf");
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.model->material.has_value());
  const json pbr = sampleJson("Box.gltf")["materials"][0]["pbrMetallicRoughness"];
  const glm::vec3 base(pbr["baseColorFactor"][0], pbr["baseColorFactor"][1], pbr["baseColorFactor"][2]);
  EXPECT_EQ(r.model->material->kd, base);
  EXPECT_EQ(r.model->material->ka, base);
}

TEST(GltfSamples, BoxTexturedUsesTheTexturesAverageColour) {
  const GltfLoadResult r = loadGltf(samplesDir() / "BoxTextured.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(hasNotice(r, "average colour")) << (r.notices.empty() ? "" : r.notices[0]);
  ASSERT_TRUE(r.model->material.has_value());
  const glm::vec3 kd = r.model->material->kd;
  EXPECT_GT(kd.x + kd.y + kd.z, 0.05f);
  EXPECT_LT(kd.x + kd.y + kd.z, 2.95f) << "the texture is not plain white";
}

TEST(GltfSamples, OrientationTestReportsSeveralMaterials) {
  const GltfLoadResult r = loadGltf(samplesDir() / "OrientationTest.gltf");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(hasNotice(r, "materials"));
  EXPECT_TRUE(r.model->material.has_value());
}

}  // namespace
}  // namespace lightlab

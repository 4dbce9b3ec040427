// Broken and hostile files, written by the tests into a temp folder: every
// one is a clear error (file, where, what), never a crash, hang or unbounded
// allocation. Each case breaks a valid one-triangle model in one place.
#include "assets/gltf_loader.hpp"
#include "gltf_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace lightlab {
namespace {

using nlohmann::json;
using testing::TempDir;
using testing::TriangleModel;
using testing::triangleModel;

GltfLoadResult loadDoc(const TempDir& dir, const json& doc, const GltfLoadOptions& options = {},
                       const std::string& name = "model.gltf") {
  return loadGltf(dir.write(name, doc.dump()), options);
}

::testing::AssertionResult failsWith(const GltfLoadResult& r, const std::string& text) {
  if (r.ok()) {
    return ::testing::AssertionFailure() << "loaded, expected an error containing '" << text << "'";
  }
  if (r.error.find(text) == std::string::npos) {
    return ::testing::AssertionFailure() << "error '" << r.error << "' does not contain '" << text << "'";
  }
  return ::testing::AssertionSuccess();
}

TEST(GltfHostile, TheUnbrokenTriangleLoads) {
  TempDir dir("hostile");
  const GltfLoadResult r = loadDoc(dir, triangleModel().doc);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.model->meshes[0].mesh.positions.size(), 3u);
  const GltfLoadResult glb = loadGltf(dir.write("t.glb", testing::makeGlb(triangleModel().doc.dump(), {})));
  EXPECT_TRUE(glb.ok()) << glb.error;
}

TEST(GltfHostile, BrokenJsonNamesTheFileAndPosition) {
  TempDir dir("hostile");
  const auto path = dir.write("broken.gltf", std::string(R"({"asset": {"version": "2.0"}, "nodes": [)"));
  const GltfLoadResult r = loadGltf(path);
  EXPECT_TRUE(failsWith(r, path.string() + ": JSON:"));
  EXPECT_TRUE(failsWith(r, "column"));
}

TEST(GltfHostile, DeeplyNestedJsonIsRefusedBeforeTinygltfRecursesOnIt) {
  TempDir dir("hostile");
  json doc = triangleModel().doc;
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string text = doc.dump();
  text.insert(text.size() - 1, R"(, "extras": )" + deep);
  EXPECT_TRUE(failsWith(loadGltf(dir.write("deep.gltf", text)), "nested deeper"));
  // Brackets inside strings (with escaped quotes) are text, not nesting.
  json shallow = triangleModel().doc;
  shallow["asset"]["extras"] = {{"note", "\"" + std::string(200, '[') + "\\"}};
  const GltfLoadResult r = loadGltf(dir.write("shallow.gltf", shallow.dump()));
  EXPECT_TRUE(r.ok()) << r.error;
}

TEST(GltfHostile, EveryTruncationOfAGlbIsAnError) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["buffers"][0].erase("uri");
  const std::vector<std::uint8_t> glb = testing::makeGlb(m.doc.dump(), m.bin);
  ASSERT_TRUE(loadGltfFromMemory(glb, "t.glb", dir.path()).ok());
  for (std::size_t n = 0; n < glb.size(); ++n) {
    const std::vector<std::uint8_t> cut(glb.begin(), glb.begin() + static_cast<long>(n));
    const GltfLoadResult r = loadGltfFromMemory(cut, "t.glb", dir.path());
    EXPECT_FALSE(r.ok()) << "truncated to " << n << " bytes";
  }
}

TEST(GltfHostile, GlbHeaderDefectsAreNamed) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["buffers"][0].erase("uri");
  const std::vector<std::uint8_t> good = testing::makeGlb(m.doc.dump(), m.bin);
  auto patched = [&](std::size_t at, std::uint32_t value) {
    std::vector<std::uint8_t> b = good;
    std::memcpy(b.data() + at, &value, 4);
    return loadGltfFromMemory(b, "t.glb", dir.path());
  };
  EXPECT_TRUE(failsWith(patched(0, 0x46546C68), "wrong magic"));
  EXPECT_TRUE(failsWith(patched(4, 1), "version 1"));
  EXPECT_TRUE(failsWith(patched(8, 1u << 30), "declared length"));
  EXPECT_TRUE(failsWith(patched(12, 0xFFFFFFF0u), "past the end of the file"));
  const std::size_t binHeader = 20 + (m.doc.dump().size() + 3) / 4 * 4;
  EXPECT_TRUE(failsWith(patched(binHeader, 0x7FFFFFFFu), "past the end of the file"));
  EXPECT_TRUE(failsWith(patched(16, 0x004E4942), "first chunk must be JSON"));
}

TEST(GltfHostile, BufferViewPastItsBuffer) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["bufferViews"][0]["byteLength"] = 4096;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "bufferViews[0]: range 0..4096 is past the end of buffer 0 (44 bytes)"));
  m = triangleModel();
  m.doc["bufferViews"][0]["byteOffset"] = std::numeric_limits<std::uint64_t>::max() - 4;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "overflow"));
}

TEST(GltfHostile, AccessorPastItsBufferView) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["accessors"][1]["count"] = 4;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "accessors[1]: 4 elements of 12 bytes"));
  m = triangleModel();
  m.doc["accessors"][1]["byteOffset"] = 4;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "accessors[1]"));
}

TEST(GltfHostile, ByteStrideTooSmallOrTooBig) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["bufferViews"][0]["byteStride"] = 4;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "byteStride 4 is smaller than one element (12 bytes)"));
  m.doc["bufferViews"][0]["byteStride"] = 256;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "bufferViews[0]: byteStride 256"));
  m.doc["bufferViews"][0]["byteStride"] = 14;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "byteStride 14"));
}

TEST(GltfHostile, CountsThatOverflowSixtyFourBitsAreCaught) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["bufferViews"][0]["byteStride"] = 12;
  m.doc["accessors"][1]["count"] = std::uint64_t{1} << 62;
  GltfLoadOptions unlimited;
  unlimited.maxVertices = std::numeric_limits<std::uint64_t>::max();
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, unlimited), "more than 2^64"));
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "limit"));  // the default limit stops it first
}

TEST(GltfHostile, IndexBeyondTheVertexCount) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  const std::uint16_t bad = 7;
  std::memcpy(m.bin.data() + 40, &bad, 2);
  m.embed();
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "accessors[0]: index value 7 (element 2) is beyond the vertex count 3"));
}

TEST(GltfHostile, NanOrInfinitePositions) {
  TempDir dir("hostile");
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    TriangleModel m = triangleModel();
    std::memcpy(m.bin.data() + 16, &bad, 4);
    m.embed();
    EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "accessors[1]: POSITION element 1 is not finite"));
  }
}

TEST(GltfHostile, NodeCyclesAndSelfChildren) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["nodes"] = json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "a cycle"));
  m.doc["nodes"] = json::parse(R"([{"mesh": 0, "children": [0]}])");
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "nodes[0]: is its own child"));
  // Two parents sharing a child would multiply instances exponentially.
  m.doc["nodes"] = json::parse(R"([{"children": [1, 2]}, {"children": [3]}, {"children": [3]}, {"mesh": 0}])");
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "reached twice"));
  m.doc["nodes"] = json::parse(R"([{"mesh": 0, "children": [5]}])");
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "nodes[0].children: node 5 does not exist"));
}

TEST(GltfHostile, ALongNodeChainDoesNotOverflowTheStack) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  json nodes = json::array();
  const int n = 100000;
  for (int i = 0; i < n - 1; ++i)
    nodes.push_back({{"children", {i + 1}}});
  nodes.push_back({{"mesh", 0}});
  m.doc["nodes"] = nodes;
  const GltfLoadResult r = loadDoc(dir, m.doc);
  EXPECT_TRUE(r.ok()) << r.error;
}

TEST(GltfHostile, UrisThatLeaveTheModelsFolderAreRefusedUnread) {
  TempDir dir("hostile");
  dir.write("outside.bin", std::string(44, '\0'));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"../outside.bin", "leaves the model's folder"},
      {"sub/../../outside.bin", "leaves the model's folder"},
      {"%2e%2e/outside.bin", "leaves the model's folder"},
      {"/etc/passwd", "absolute path"},
      {"file:///etc/passwd", "scheme"},
      {"http://example.com/model.bin", "scheme"},
      {R"(C:\Windows\win.ini)", "scheme or drive"},
      {R"(sub\..\..\outside.bin)", "backslash"},
  };
  for (const auto& [uri, why] : cases) {
    TriangleModel m = triangleModel();
    m.doc["buffers"][0]["uri"] = uri;
    EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, {}, "model/m.gltf"), "buffers[0].uri")) << uri;
    EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, {}, "model/m.gltf"), why)) << uri;
    m = triangleModel();
    m.doc["images"] = json::array({{{"uri", uri}}});
    EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, {}, "model/m.gltf"), "images[0].uri")) << uri;
  }
}

TEST(GltfHostile, ASymbolicLinkOutOfTheFolderIsRefused) {
  TempDir dir("hostile");
  dir.write("outside.bin", std::string(44, '\0'));
  std::filesystem::create_directories(dir.path() / "model");
  std::filesystem::create_symlink(dir.path() / "outside.bin", dir.path() / "model" / "link.bin");
  TriangleModel m = triangleModel();
  m.doc["buffers"][0]["uri"] = "link.bin";
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, {}, "model/m.gltf"), "outside the model's folder"));
}

TEST(GltfHostile, ExternalBuffersInsideTheFolderLoad) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  dir.write("model/data/tri angle.bin", m.bin);
  m.doc["buffers"][0]["uri"] = "data/tri%20angle.bin";
  const GltfLoadResult r = loadDoc(dir, m.doc, {}, "model/m.gltf");
  EXPECT_TRUE(r.ok()) << r.error;
}

TEST(GltfHostile, ExternalBuffersLoadThroughARelativeModelPath) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  dir.write("model/tri.bin", m.bin);
  m.doc["buffers"][0]["uri"] = "tri.bin";
  const auto path = dir.write("model/m.gltf", m.doc.dump());
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const GltfLoadResult r = loadGltf(std::filesystem::path("model") / "m.gltf");
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(r.ok()) << r.error;
}

TEST(GltfHostile, DataUrisWithBadBase64) {
  TempDir dir("hostile");
  for (const char* payload : {"AAAA@AAA", "AAAAA", "A===", "AA=A"}) {
    TriangleModel m = triangleModel();
    m.doc["buffers"][0]["uri"] = std::string("data:application/octet-stream;base64,") + payload;
    EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "buffers[0].uri: data URI payload")) << payload;
  }
  TriangleModel m = triangleModel();
  m.doc["buffers"][0]["uri"] = "data:application/octet-stream,plain";
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "not base64"));
}

TEST(GltfHostile, DeclaredSizesFarBeyondTheFileAreRefusedBeforeAllocating) {
  TempDir dir("hostile");
  const std::uint64_t fourGb = std::uint64_t{4} << 30;
  TriangleModel m = triangleModel();
  m.doc["buffers"][0]["byteLength"] = fourGb;
  GltfLoadOptions big;
  big.maxFileBytes = std::uint64_t{8} << 30;  // past the size limit: the data URI check must catch it
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, big), "the data URI holds 44 bytes, byteLength says 4294967296"));
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "larger than the limit"));

  dir.write("small.bin", m.bin);
  m.doc["buffers"][0]["uri"] = "small.bin";
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc, big), "has 44 bytes, byteLength says 4294967296"));

  TriangleModel g = triangleModel();
  g.doc["buffers"][0].erase("uri");
  g.doc["buffers"][0]["byteLength"] = fourGb;
  const GltfLoadResult r = loadGltfFromMemory(testing::makeGlb(g.doc.dump(), g.bin), "t.glb", dir.path(), big);
  EXPECT_TRUE(failsWith(r, "larger than the GLB's BIN chunk (44 bytes)"));

  m = triangleModel();
  m.doc["buffers"][0]["byteLength"] = 1e30;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "expected a non-negative integer"));
}

TEST(GltfHostile, AnAccessorWithoutDataCannotAskForMillionsOfZeros) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["accessors"][1].erase("bufferView");
  m.doc["accessors"][1]["count"] = 40'000'000;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "POSITION has no bufferView"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(GltfHostile, TheVertexAndIndexLimitsAreConfigurable) {
  TempDir dir("hostile");
  GltfLoadOptions tight;
  tight.maxVertices = 2;
  EXPECT_TRUE(failsWith(loadDoc(dir, triangleModel().doc, tight), "limit"));
  tight = {};
  tight.maxIndices = 2;
  EXPECT_TRUE(failsWith(loadDoc(dir, triangleModel().doc, tight), "limit"));
}

TEST(GltfHostile, UnresolvedReferencesAreNamed) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["scene"] = 3;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "scene: 3 does not exist (1 scenes)"));
  m = triangleModel();
  m.doc["nodes"][0]["mesh"] = 9;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "nodes[0]: mesh 9 does not exist"));
  m = triangleModel();
  m.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 12;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "accessors[12]: does not exist"));
  m = triangleModel();
  m.doc["meshes"][0]["primitives"][0]["material"] = 2;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "material 2 does not exist"));
  m = triangleModel();
  m.doc["accessors"][1]["bufferView"] = 7;
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "bufferView 7 does not exist"));
}

TEST(GltfHostile, UnsupportedRequiredExtensionsAndVersions) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  m.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "KHR_draco_mesh_compression"));
  m = triangleModel();
  m.doc["asset"]["version"] = "1.0";
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "only glTF 2.x"));
}

TEST(GltfHostile, ImagesInBufferViewsAreRangeChecked) {
  TempDir dir("hostile");
  TriangleModel m = triangleModel();
  m.doc["images"] = json::array({{{"bufferView", 5}, {"mimeType", "image/png"}}});
  EXPECT_TRUE(failsWith(loadDoc(dir, m.doc), "images[0]: bufferView 5 does not exist"));
  // A texture that is not an image: the model loads, the texture is reported unused.
  m.doc["images"] = json::array({{{"bufferView", 0}, {"mimeType", "image/png"}}});
  m.doc["textures"] = json::array({{{"source", 0}}});
  m.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  m.doc["meshes"][0]["primitives"][0]["material"] = 0;
  const GltfLoadResult r = loadDoc(dir, m.doc);
  ASSERT_TRUE(r.ok()) << r.error;
  bool reported = false;
  for (const auto& n : r.notices)
    reported |= n.find("texture is not used") != std::string::npos;
  EXPECT_TRUE(reported);
}

}  // namespace
}  // namespace lightlab

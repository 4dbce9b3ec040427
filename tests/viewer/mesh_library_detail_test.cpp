// MeshLibrary's simplified copies (issue 13): built for large meshes only,
// handed out only at MeshDetail::Simplified, with the full mesh's bounds,
// and never built for a library that did not ask (headless renders).
#include "assets/mesh_simplification.hpp"
#include "render/mesh_library.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

namespace lightlab {
namespace {

const std::filesystem::path kNoFolder;

std::size_t triangles(const ResolvedMesh& mesh) {
  std::size_t n = 0;
  for (const MeshPart& part : mesh.parts) {
    n += part.mesh->triangleCount();
  }
  return n;
}

TEST(MeshLibraryDetail, SimplifiedDetailDrawsTheCopyOnceItIsBuilt) {
  MeshLibrary meshes;
  meshes.enableSimplifiedCopies();
  meshes.setTessellation({600, 300});
  const std::size_t full = triangles(meshes.resolve(BuiltinMesh::Sphere, kNoFolder));
  ASSERT_GT(full, assets::kSimplifyAboveTriangles);
  meshes.copyBuilder().waitForAll();
  meshes.setDetail(MeshDetail::Simplified);
  const ResolvedMesh& simple = meshes.resolve(BuiltinMesh::Sphere, kNoFolder);
  EXPECT_LE(triangles(simple), assets::kSimplifiedTriangles);
  ASSERT_EQ(simple.parts.size(), 1u);
  EXPECT_NE(simple.parts[0].key, meshes.resolve(BuiltinMesh::Cube, kNoFolder).parts[0].key);
  // Its own GPU key, and the full mesh's bounds (a framed camera stays put).
  meshes.setDetail(MeshDetail::Full);
  const ResolvedMesh& again = meshes.resolve(BuiltinMesh::Sphere, kNoFolder);
  EXPECT_EQ(triangles(again), full);
  EXPECT_NE(simple.parts[0].key, again.parts[0].key);
  EXPECT_EQ(simple.bounds.min, again.bounds.min);
  EXPECT_EQ(simple.bounds.max, again.bounds.max);
}

TEST(MeshLibraryDetail, TriangleCountsSayWhatIsDrawn) {
  MeshLibrary meshes;
  meshes.enableSimplifiedCopies();
  meshes.setTessellation({600, 300});
  Scene scene;
  scene.objects.resize(2);
  scene.objects[0].mesh = BuiltinMesh::Sphere;
  scene.objects[1].mesh = BuiltinMesh::Cube;
  meshes.resolve(BuiltinMesh::Sphere, kNoFolder);
  meshes.copyBuilder().waitForAll();
  const TriangleCounts atRest = meshes.triangleCounts(scene, kNoFolder);
  EXPECT_FALSE(atRest.simplified());
  meshes.setDetail(MeshDetail::Simplified);
  const TriangleCounts moving = meshes.triangleCounts(scene, kNoFolder);
  EXPECT_TRUE(moving.simplified());
  EXPECT_EQ(moving.full, atRest.full);
  EXPECT_LE(moving.drawn, assets::kSimplifiedTriangles + 12);  // the cube stays as it is
  EXPECT_EQ(meshes.detail(), MeshDetail::Simplified);          // counting does not change the detail
}

TEST(MeshLibraryDetail, NoCopyUnlessAskedFor) {
  MeshLibrary meshes;  // as lightlab render and handouts have it
  meshes.setTessellation({600, 300});
  const std::size_t full = triangles(meshes.resolve(BuiltinMesh::Sphere, kNoFolder));
  meshes.copyBuilder().waitForAll();
  meshes.setDetail(MeshDetail::Simplified);
  EXPECT_EQ(triangles(meshes.resolve(BuiltinMesh::Sphere, kNoFolder)), full);
}

TEST(MeshLibraryDetail, SmallMeshesHaveNoCopy) {
  MeshLibrary meshes;
  meshes.enableSimplifiedCopies();
  meshes.setTessellation({256, 128});
  const std::size_t full = triangles(meshes.resolve(BuiltinMesh::Sphere, kNoFolder));
  meshes.copyBuilder().waitForAll();
  meshes.setDetail(MeshDetail::Simplified);
  EXPECT_EQ(triangles(meshes.resolve(BuiltinMesh::Sphere, kNoFolder)), full);
}

// A copy starts only after a frame is on screen: its build would otherwise
// take a core from the large model's first frame (2 cores, llvmpipe).
TEST(SimplifiedMeshBuilder, ACopyWaitsForAFrameOnScreen) {
  SimplifiedMeshBuilder builder;
  const auto mesh = std::make_shared<const TriangleMesh>(makeSphere({64, 32}));  // built in milliseconds
  const std::shared_ptr<PendingCopy> copy = builder.request(mesh, assets::SimplifyOptions{});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(copy->ready.load()) << "the copy was built before any frame was shown";
  EXPECT_TRUE(builder.frameShown());
  builder.waitForAll();
  EXPECT_TRUE(copy->ready.load());
  EXPECT_FALSE(builder.frameShown()) << "nothing is left to start";
}

}  // namespace
}  // namespace lightlab

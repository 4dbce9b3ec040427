// DrawnView (viewer/drawn_view.hpp): the view is drawn again when anything
// its picture is made of changed, and only then.
#include "viewer/drawn_view.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace lightlab {
namespace {

struct Inputs {
  Scene scene;
  std::filesystem::path base = "/lectures";
  Camera camera;
  RenderOptions options;
  Viewport viewport{800, 600};
  const SceneRenderer* renderer = reinterpret_cast<const SceneRenderer*>(0x1000);
  std::uint64_t rendererRevision = 1;
  MeshDetail detail = MeshDetail::Full;
  std::uint64_t meshRevision = 3;

  ViewInputs view() const {
    return {scene, base, camera, options, viewport, renderer, rendererRevision, detail, meshRevision};
  }
};

TEST(DrawnView, NothingIsDrawnYet) {
  const DrawnView drawn;
  EXPECT_FALSE(drawn.sameAs(Inputs{}.view()));
}

TEST(DrawnView, TheSameInputsShowTheLastPicture) {
  DrawnView drawn;
  Inputs now;
  drawn.remember(now.view());
  EXPECT_TRUE(drawn.sameAs(now.view()));
  const Inputs copy = now;  // equal values, other objects
  EXPECT_TRUE(drawn.sameAs(copy.view()));
  drawn.forget();
  EXPECT_FALSE(drawn.sameAs(now.view()));
}

TEST(DrawnView, AnyChangeDrawsAgain) {
  const std::vector<std::pair<std::string, std::function<void(Inputs&)>>> changes = {
      {"α", [](Inputs& i) { i.scene.objects[0].material.shininess += 1.0f; }},
      {"a light", [](Inputs& i) { i.scene.lights[0].position.x += 0.01f; }},
      {"a light more", [](Inputs& i) { i.scene.lights.push_back(Light{}); }},
      {"the lighting model", [](Inputs& i) { i.scene.lighting.model = LightingModel::BlinnPhong; }},
      {"the background", [](Inputs& i) { i.scene.background.x = 0.5f; }},
      {"the camera", [](Inputs& i) { i.camera.eye.x += 0.01f; }},
      {"the scene's folder", [](Inputs& i) { i.base = "/elsewhere"; }},
      {"the normal matrix", [](Inputs& i) { i.options.normalMode = NormalTransformMode::ModelMatrix; }},
      {"the term view", [](Inputs& i) { i.options.terms = TermView::Specular; }},
      {"the markers", [](Inputs& i) { i.options.drawLightMarkers = !i.options.drawLightMarkers; }},
      {"the view's size", [](Inputs& i) { i.viewport.width = 801; }},
      {"another renderer", [](Inputs& i) { i.renderer = reinterpret_cast<const SceneRenderer*>(0x2000); }},
      {"reloaded shaders", [](Inputs& i) { ++i.rendererRevision; }},
      {"the simplified meshes", [](Inputs& i) { i.detail = MeshDetail::Simplified; }},
      {"a mesh loaded or reloaded", [](Inputs& i) { ++i.meshRevision; }},
  };
  for (const auto& [what, change] : changes) {
    DrawnView drawn;
    const Inputs before;
    drawn.remember(before.view());
    Inputs after = before;
    change(after);
    EXPECT_FALSE(drawn.sameAs(after.view())) << what << " changed, and the old picture would be shown";
    drawn.remember(after.view());
    EXPECT_TRUE(drawn.sameAs(after.view())) << what;
  }
}

}  // namespace
}  // namespace lightlab

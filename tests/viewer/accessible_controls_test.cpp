// The panels' controls as the accessible mirror gets them, with Dear ImGui
// running headless (a context and a font atlas, no window and no GL): what
// the Material and Lighting model panels record, and input from the mirror
// changing the scene through the same widgets as a click or a drag.
#include "ui/accessible_controls.hpp"
#include "headless_imgui.hpp"
#include "ui/panels.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <string>

namespace lightlab {
namespace {

class AccessibleControlsTest : public ::testing::Test {
 protected:
  void SetUp() override { test::startHeadlessImGui(); }
  void TearDown() override { test::stopHeadlessImGui(); }

  // One frame of the Material and Lighting model panels; true when the scene changed.
  bool frame(Scene& scene, UiState& ui) {
    ImGui::NewFrame();
    accessible::beginFrame();
    ImGui::SetNextWindowSize(ImVec2(420.0f, 700.0f));
    ImGui::Begin("Controls");
    bool changed = materialPanel(scene, ui);
    changed |= modelPanel(scene, ui);
    ImGui::End();
    listChanged = accessible::endFrame();
    ImGui::EndFrame();
    return changed;
  }

  bool listChanged = false;  ///< what the last frame's endFrame() said

  static const accessible::Control* named(const std::string& name) {
    const auto& all = accessible::controls();
    const auto it = std::find_if(all.begin(), all.end(), [&](const accessible::Control& c) { return c.name == name; });
    return it == all.end() ? nullptr : &*it;
  }
};

TEST_F(AccessibleControlsTest, ThePanelsRecordEveryControlWithItsRoleNameAndValue) {
  Scene scene = defaultScene();
  UiState ui;
  frame(scene, ui);
  const accessible::Control* alpha = named("α shininess");
  ASSERT_NE(alpha, nullptr);
  EXPECT_EQ(alpha->role, accessible::Role::Slider);
  EXPECT_EQ(alpha->valueText, "32.0");
  EXPECT_GT(alpha->right - alpha->left, 50.0f) << "where the slider was drawn";
  const accessible::Control* exact = named("α shininess, exact value");
  ASSERT_NE(exact, nullptr);
  EXPECT_EQ(exact->role, accessible::Role::Number);
  EXPECT_FLOAT_EQ(exact->value, 32.0f);
  const accessible::Control* ks = named("k_s");
  ASSERT_NE(ks, nullptr);
  EXPECT_EQ(ks->role, accessible::Role::Slider);
  EXPECT_FALSE(ks->description.empty()) << "its (?) is its description";
  const accessible::Control* red = named("k_d diffuse red");
  ASSERT_NE(red, nullptr);
  EXPECT_EQ(red->group, "k_d diffuse");
  const accessible::Control* phong = named("Phong");
  ASSERT_NE(phong, nullptr);
  EXPECT_EQ(phong->role, accessible::Role::Radio);
  EXPECT_EQ(phong->group, "Lighting model");
  EXPECT_TRUE(phong->checked);
  EXPECT_FALSE(phong->description.empty()) << "its tooltip, s = max(r·v, 0)";
  const accessible::Control* blinn = named("Blinn-Phong");
  ASSERT_NE(blinn, nullptr);
  EXPECT_FALSE(blinn->checked);
  ASSERT_NE(named("Match highlight size"), nullptr);
  EXPECT_EQ(named("Match highlight size")->role, accessible::Role::Checkbox);

  const std::string json = accessible::controlsJson(accessible::controls());
  EXPECT_NE(json.find("\"n\":\"α shininess\""), std::string::npos);
  EXPECT_NE(json.find("\"r\":\"radio\""), std::string::npos);
}

TEST_F(AccessibleControlsTest, InputFromTheMirrorChangesTheSceneThroughTheSameWidgets) {
  Scene scene = defaultScene();
  UiState ui;
  frame(scene, ui);
  accessible::post({named("α shininess, exact value")->key, accessible::Input::Kind::SetValue, 100.0f, {}});
  EXPECT_TRUE(frame(scene, ui));
  EXPECT_FLOAT_EQ(scene.objects[0].material.shininess, 100.0f);
  EXPECT_EQ(named("α shininess")->valueText, "100.0") << "the list says what the slider now shows";

  // Past the slider's end the widget clamps, as for a typed value.
  accessible::post({named("α shininess, exact value")->key, accessible::Input::Kind::SetValue, 1e9f, {}});
  frame(scene, ui);
  EXPECT_LE(scene.objects[0].material.shininess, 10000.0f);

  // Arrow keys on the mirror's slider: steps in α's log space, up and back.
  scene.objects[0].material.shininess = 32.0f;
  frame(scene, ui);
  const float before = scene.objects[0].material.shininess;
  accessible::post({named("α shininess")->key, accessible::Input::Kind::Step, 10.0f, {}});
  EXPECT_TRUE(frame(scene, ui));
  const float up = scene.objects[0].material.shininess;
  EXPECT_GT(up, before * 2.0f) << "ten steps of a hundredth of the log scale each";
  accessible::post({named("α shininess")->key, accessible::Input::Kind::Step, -10.0f, {}});
  frame(scene, ui);
  EXPECT_NEAR(scene.objects[0].material.shininess, before, before * 1e-3f);

  // A choice: the lighting model.
  accessible::post({named("Blinn-Phong")->key, accessible::Input::Kind::Activate, 0.0f, {}});
  EXPECT_TRUE(frame(scene, ui));
  EXPECT_EQ(scene.lighting.model, LightingModel::BlinnPhong);
  frame(scene, ui);
  EXPECT_TRUE(named("Blinn-Phong")->checked);

  // A component of a colour.
  accessible::post({named("k_d diffuse red")->key, accessible::Input::Kind::SetValue, 0.25f, {}});
  frame(scene, ui);
  EXPECT_FLOAT_EQ(scene.objects[0].material.kd.x, 0.25f);
  accessible::post({named("k_d diffuse green")->key, accessible::Input::Kind::SetValue, 7.0f, {}});
  frame(scene, ui);
  EXPECT_FLOAT_EQ(scene.objects[0].material.kd.y, 1.0f) << "a reflectance stays within [0, 1]";

  // A box.
  accessible::post({named("Match highlight size")->key, accessible::Input::Kind::Activate, 0.0f, {}});
  frame(scene, ui);
  EXPECT_TRUE(ui.matchHighlight);
}

TEST_F(AccessibleControlsTest, InputForAControlNoLongerDrawnIsDropped) {
  Scene scene = defaultScene();
  UiState ui;
  frame(scene, ui);
  accessible::post({12345u, accessible::Input::Kind::Activate, 0.0f, {}});
  EXPECT_TRUE(accessible::inputWaiting());
  for (int i = 0; i < 4; ++i) {
    frame(scene, ui);
  }
  EXPECT_FALSE(accessible::inputWaiting());
}

TEST_F(AccessibleControlsTest, AFrameLikeTheLastOneIsNoChangeForTheMirror) {
  Scene scene = defaultScene();
  UiState ui;
  frame(scene, ui);
  frame(scene, ui);
  frame(scene, ui);
  EXPECT_FALSE(listChanged) << "nothing moved: the page's elements stay as they are";
  scene.objects[0].material.shininess = 64.0f;
  frame(scene, ui);
  EXPECT_TRUE(listChanged) << "α changed";
}

}  // namespace
}  // namespace lightlab

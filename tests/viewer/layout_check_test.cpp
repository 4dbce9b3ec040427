// ui/layout_check: text that does not fit, read off what the widgets record
// with Dear ImGui headless (ImGui's own default font, whose atlas has no CJK
// glyphs). Each case is drawn twice, once fitting and once not, so the
// check is seen both to pass and to fail.
#include "ui/layout_check.hpp"

#include "headless_imgui.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/widgets.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

namespace lightlab {
namespace {

class LayoutCheckTest : public ::testing::Test {
 protected:
  void SetUp() override { test::startHeadlessImGui(); }
  void TearDown() override { test::stopHeadlessImGui(); }

  // The problems of one window `width` px wide (at x = 100) holding what `draw` draws.
  std::vector<std::string> problems(float width, const std::function<void()>& draw) {
    for (int frame = 0; frame < 3; ++frame) {  // a window finds its size over its first frames
      ImGui::NewFrame();
      accessible::beginFrame();
      ImGui::SetNextWindowPos(ImVec2(100.0f, 100.0f));
      ImGui::SetNextWindowSize(ImVec2(width, 400.0f));
      ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
      draw();
      ImGui::End();
      ImGui::Render();
      accessible::endFrame();
    }
    return layoutProblems(accessible::controls());
  }
};

TEST_F(LayoutCheckTest, AButtonOfAWidthOfItsOwnMustHoldItsLabel) {
  const auto draw = [] { widgets::button("Exportieren als WebGL-Seite", 90.0f); };
  const std::vector<std::string> cut = problems(400.0f, draw);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NE(cut[0].find("button \"Exportieren als WebGL-Seite\": its label is "), std::string::npos) << cut[0];
  EXPECT_NE(cut[0].find("px wider than its frame"), std::string::npos) << cut[0];
  EXPECT_TRUE(problems(400.0f, [] { widgets::button("Export", 90.0f); }).empty());
  EXPECT_TRUE(problems(400.0f, [] { widgets::button("Exportieren als WebGL-Seite"); }).empty())
      << "a button sized to its label";
}

TEST_F(LayoutCheckTest, ARowThatRunsPastItsWindowsEdgeIsOut) {
  const auto row = [] {
    widgets::radio("Shading", "Pro Fragment", true);
    ImGui::SameLine();
    widgets::radio("Shading", "Pro Eckpunkt", false);
  };
  const std::vector<std::string> cut = problems(180.0f, row);
  ASSERT_FALSE(cut.empty());
  EXPECT_NE(cut.back().find("radio button \"Pro Eckpunkt\": runs "), std::string::npos) << cut.back();
  EXPECT_NE(cut.back().find("past its window's right edge"), std::string::npos) << cut.back();
  EXPECT_TRUE(problems(400.0f, row).empty());
}

TEST_F(LayoutCheckTest, TextWrappedAtTheWindowsWidthFitsAndUnwrappedDoesNot) {
  const std::string words = "Eine einzige .html-Datei, die diese Szene mit reinem WebGL zeichnet";
  EXPECT_TRUE(problems(200.0f, [&] { widgets::text(words, true); }).empty());
  const std::vector<std::string> cut = problems(200.0f, [&] { widgets::text(words); });
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NE(cut[0].find("text \"Eine einzige"), std::string::npos) << cut[0];
}

TEST_F(LayoutCheckTest, ASectionsHeaderMustHoldItsLabel) {
  EXPECT_TRUE(problems(400.0f, [] { widgets::section("Beleuchtungsmodell", true); }).empty());
  const std::vector<std::string> cut = problems(120.0f, [] { widgets::section("Beleuchtungsmodell", true); });
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NE(cut[0].find("section \"Beleuchtungsmodell\": its label is "), std::string::npos) << cut[0];
}

TEST_F(LayoutCheckTest, CharactersTheFontHasNoGlyphForAreNamed) {
  const std::vector<std::string> cut = problems(400.0f, [] { widgets::button("材质 k_d"); });
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NE(cut[0].find("characters without a glyph (drawn as '?'): 材质"), std::string::npos) << cut[0];
  EXPECT_TRUE(problems(400.0f, [] { widgets::button("Matériau k_d × 2"); }).empty()) << "Latin-1 is in the font";
}

}  // namespace
}  // namespace lightlab

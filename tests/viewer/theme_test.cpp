// The themes' colours against WCAG 2.1's contrast minimums, computed from
// the colours themselves (the fast check; tests/e2e/theme_contrast_e2e.py
// measures the same on screenshots), and the theme kept in viewer.json.
#include "ui/theme.hpp"
#include "ui/theme_colours.hpp"
#include "viewer/viewer_settings.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace lightlab {
namespace {

// WCAG 2.1's relative luminance of an sRGB colour (the sRGB transfer
// function's 0.04045; WCAG's text has 0.03928, which no 8-bit value tells apart).
double luminance(const ImVec4& c) {
  const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * linear(c.x) + 0.7152 * linear(c.y) + 0.0722 * linear(c.z);
}

double ratio(const ImVec4& a, const ImVec4& b) {
  const double la = luminance(a);
  const double lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

// `c` drawn over the opaque `under`, as ImGui's blending does (in the
// framebuffer's sRGB values).
ImVec4 over(const ImVec4& c, const ImVec4& under) {
  const float a = c.w;
  return ImVec4(c.x * a + under.x * (1 - a), c.y * a + under.y * (1 - a), c.z * a + under.z * (1 - a), 1.0f);
}

const ImVec4 kBlack(0, 0, 0, 1);
const ImVec4 kWhite(1, 1, 1, 1);

struct Case {
  Theme theme;
  std::string name;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class ThemeContrast : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override { theme::apply(m_style, GetParam().theme); }
  const ImVec4& col(ImGuiCol i) const { return m_style.Colors[i]; }
  // A window's background as drawn over the 3D view: the scene may be
  // black or white behind a panel that is not quite opaque.
  std::vector<ImVec4> panels(ImGuiCol background) const {
    const ImVec4& c = col(background);
    return {over(c, kBlack), over(c, kWhite)};
  }
  // The worst ratio of `fg` (drawn over each of `bgs`) against them.
  static double worst(const ImVec4& fg, const std::vector<ImVec4>& bgs) {
    double w = 1e9;
    for (const ImVec4& bg : bgs) {
      w = std::min(w, ratio(over(fg, bg), bg));
    }
    return w;
  }
  // `fill` (a frame, a button, a header) drawn on each of `bgs`.
  static std::vector<ImVec4> on(const ImVec4& fill, const std::vector<ImVec4>& bgs) {
    std::vector<ImVec4> out;
    out.reserve(bgs.size());
    for (const ImVec4& bg : bgs) {
      out.push_back(over(fill, bg));
    }
    return out;
  }
  ImGuiStyle m_style;
};

constexpr double kText = 4.5;      // 1.4.3
constexpr double kBoundary = 3.0;  // 1.4.11

TEST_P(ThemeContrast, TextIsAtLeast4p5OnEveryBackgroundItIsDrawnOn) {
  const auto window = panels(ImGuiCol_WindowBg);
  const auto popup = panels(ImGuiCol_PopupBg);
  std::vector<ImVec4> all = window;
  all.insert(all.end(), popup.begin(), popup.end());
  for (ImGuiCol fill : {ImGuiCol_FrameBg, ImGuiCol_FrameBgHovered, ImGuiCol_FrameBgActive, ImGuiCol_Button,
                        ImGuiCol_ButtonHovered, ImGuiCol_ButtonActive, ImGuiCol_Header, ImGuiCol_HeaderHovered,
                        ImGuiCol_HeaderActive, ImGuiCol_TitleBg, ImGuiCol_TitleBgActive, ImGuiCol_MenuBarBg,
                        ImGuiCol_TableHeaderBg, ImGuiCol_PlotHistogram, ImGuiCol_TextSelectedBg}) {
    const auto filled = on(col(fill), window);
    all.insert(all.end(), filled.begin(), filled.end());
    EXPECT_GE(worst(col(ImGuiCol_Text), filled), kText) << "Text on " << ImGui::GetStyleColorName(fill);
  }
  EXPECT_GE(worst(col(ImGuiCol_Text), window), kText) << "Text on WindowBg";
  EXPECT_GE(worst(col(ImGuiCol_Text), popup), kText) << "Text on PopupBg";
  // TextDisabled carries hints and the menus' group names, not only
  // disabled controls (which 1.4.3 exempts): held to the same minimum.
  for (ImGuiCol fill : {ImGuiCol_WindowBg, ImGuiCol_PopupBg, ImGuiCol_MenuBarBg}) {
    EXPECT_GE(worst(col(ImGuiCol_TextDisabled), panels(fill)), kText)
        << "TextDisabled on " << ImGui::GetStyleColorName(fill);
  }
  EXPECT_GE(worst(col(ImGuiCol_TextDisabled), on(col(ImGuiCol_FrameBg), window)), kText)
      << "TextDisabled on FrameBg (the exercise editor's line numbers)";
}

TEST_P(ThemeContrast, ControlBoundariesAreAtLeast3To1) {
  EXPECT_GE(m_style.FrameBorderSize, 1.0f) << "frames need a border: their fill alone is the boundary otherwise";
  const auto window = panels(ImGuiCol_WindowBg);
  EXPECT_GE(worst(col(ImGuiCol_Border), window), kBoundary) << "a frame's border against the panel";
  EXPECT_GE(worst(col(ImGuiCol_Border), panels(ImGuiCol_PopupBg)), kBoundary) << "a frame's border in a popup";
  // What shows a control's state against the field it sits in.
  const struct {
    ImGuiCol mark;
    ImGuiCol field;
  } states[] = {{ImGuiCol_SliderGrab, ImGuiCol_FrameBg},
                {ImGuiCol_SliderGrab, ImGuiCol_FrameBgHovered},
                {ImGuiCol_SliderGrabActive, ImGuiCol_FrameBgActive},
                {ImGuiCol_CheckMark, ImGuiCol_FrameBg},
                {ImGuiCol_CheckMark, ImGuiCol_FrameBgHovered},
                {ImGuiCol_ScrollbarGrab, ImGuiCol_ScrollbarBg}};
  for (const auto& s : states) {
    EXPECT_GE(worst(col(s.mark), on(col(s.field), window)), kBoundary)
        << ImGui::GetStyleColorName(s.mark) << " on " << ImGui::GetStyleColorName(s.field);
  }
}

TEST_P(ThemeContrast, LightLabsOwnColoursAreReadableOnTheirPanels) {
  const ThemeColours& t = theme::colours(GetParam().theme);
  auto window = panels(ImGuiCol_WindowBg);
  const auto popup = panels(ImGuiCol_PopupBg);
  window.insert(window.end(), popup.begin(), popup.end());
  const struct {
    const char* name;
    ImVec4 colour;
  } texts[] = {{"errorText", t.errorText},
               {"warningText", t.warningText},
               {"successText", t.successText},
               {"markedNumber", t.markedNumber},
               {"correctNormal", t.correctNormal},
               {"wrongNormal", t.wrongNormal},
               {"plotAxis", t.plotAxis},
               {"plotHalfWidth", t.plotHalfWidth},
               {"vectorN", t.vectorN},
               {"vectorL", t.vectorL},
               {"vectorV", t.vectorV},
               {"vectorR", t.vectorR},
               {"vectorH", t.vectorH}};
  for (const auto& x : texts) {
    EXPECT_GE(worst(x.colour, window), kText) << x.name;
  }
  const auto field = on(col(ImGuiCol_FrameBg), panels(ImGuiCol_WindowBg));
  EXPECT_GE(worst(t.errorLineNumber, on(t.errorLineBg, field)), kText) << "errorLineNumber";
  EXPECT_GE(worst(col(ImGuiCol_Text), on(t.errorLineBg, field)), kText) << "Text on errorLineBg";
  // Notices float over the view at 85 % (notices.cpp's SetNextWindowBgAlpha).
  for (const auto& [bg, what] :
       {std::pair{t.noticeErrorBg, "noticeErrorBg"}, std::pair{t.noticeInfoBg, "noticeInfoBg"}}) {
    const ImVec4 shown(bg.x, bg.y, bg.z, 0.85f);
    const std::vector<ImVec4> behind = {over(shown, kBlack), over(shown, kWhite)};
    EXPECT_GE(worst(col(ImGuiCol_Text), behind), kText) << "Text on " << what;
    if (std::string(what) == "noticeErrorBg") {
      EXPECT_GE(worst(t.noticeErrorText, behind), kText) << "noticeErrorText";
    }
  }
  const struct {
    const char* name;
    ImVec4 colour;
  } lines[] = {{"plotPhong", t.plotPhong},  {"plotBlinnSame", t.plotBlinnSame}, {"plotMatched", t.plotMatched},
               {"plotBroad", t.plotBroad},  {"plotMetals", t.plotMetals},       {"bandBroad", t.bandBroad},
               {"bandMetals", t.bandMetals}};
  for (const auto& x : lines) {
    EXPECT_GE(worst(x.colour, window), kBoundary) << x.name << " on the panel";
  }
  EXPECT_GE(worst(t.bandBroad, field), kBoundary) << "bandBroad on the α slider's field";
  EXPECT_GE(worst(t.bandMetals, field), kBoundary) << "bandMetals on the α slider's field";
}

INSTANTIATE_TEST_SUITE_P(Themes, ThemeContrast,
                         ::testing::Values(Case{Theme::Dark, "Dark"}, Case{Theme::Projector, "Projector"},
                                           Case{Theme::HighContrast, "HighContrast"}),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(Theme, KeysRoundTripAndUnknownOnesAreNone) {
  for (Theme t : kThemes) {
    EXPECT_EQ(theme::fromKey(theme::key(t)), t);
  }
  EXPECT_EQ(theme::fromKey("sepia"), std::nullopt);
  EXPECT_EQ(theme::key(Theme::HighContrast), "high-contrast");
}

TEST(Theme, TheContextsThemeIsDarkUntilOneIsMadeCurrent) {
  ImGuiContext* context = ImGui::CreateContext();
  EXPECT_EQ(theme::current(), Theme::Dark);
  theme::makeCurrent(Theme::Projector);
  EXPECT_EQ(theme::current(), Theme::Projector);
  EXPECT_EQ(&theme::colours(), &theme::colours(Theme::Projector));
  ImGui::DestroyContext(context);
}

// The settings file: a theme is kept under "theme"; a file from before
// themes keeps high contrast where it was presenting in it.
class ThemeSetting : public ::testing::Test {
 protected:
  void SetUp() override {
    m_folder = std::filesystem::temp_directory_path() /
               ("lightlab-theme-test-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(m_folder);
    std::filesystem::create_directories(m_folder);
  }
  void TearDown() override { std::filesystem::remove_all(m_folder); }
  ViewerSettings load(const std::string& json, std::vector<std::string>* notices) {
    std::ofstream(m_folder / "viewer.json") << json;
    return ConfigStore(m_folder).loadSettings(notices);
  }
  std::filesystem::path m_folder;
};

TEST_F(ThemeSetting, IsKeptAndReadBack) {
  ConfigStore store(m_folder);
  ViewerSettings s;
  s.theme = Theme::Projector;
  ASSERT_EQ(store.saveSettings(s), std::nullopt);
  std::vector<std::string> notices;
  EXPECT_EQ(store.loadSettings(&notices).theme, Theme::Projector);
  EXPECT_TRUE(notices.empty());
}

TEST_F(ThemeSetting, OldFilePresentingInHighContrastStartsInHighContrast) {
  std::vector<std::string> notices;
  EXPECT_EQ(load(R"({"presentation": true, "high_contrast": true})", &notices).theme, Theme::HighContrast);
  EXPECT_EQ(load(R"({"presentation": true})", &notices).theme, Theme::HighContrast)
      << "high_contrast was true by default";
  EXPECT_EQ(load(R"({"presentation": true, "high_contrast": false})", &notices).theme, std::nullopt);
  EXPECT_EQ(load(R"({"presentation": false, "high_contrast": true})", &notices).theme, std::nullopt);
  EXPECT_TRUE(notices.empty());
}

TEST_F(ThemeSetting, UnknownThemeFallsBackToDarkWithANoticeAndKeepsTheRest) {
  std::vector<std::string> notices;
  const ViewerSettings s = load(R"({"theme": "sepia", "window_width": 900})", &notices);
  EXPECT_EQ(s.theme, Theme::Dark);
  EXPECT_EQ(s.windowWidth, 900);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("Ignored the saved theme \"sepia\""), std::string::npos) << notices[0];
}

TEST_F(ThemeSetting, NoneSavedOnAFirstStart) {
  std::vector<std::string> notices;
  EXPECT_EQ(ConfigStore(m_folder).loadSettings(&notices).theme, std::nullopt);
}

}  // namespace
}  // namespace lightlab

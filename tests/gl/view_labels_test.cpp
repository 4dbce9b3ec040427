// Labels in exported images: the layout (render/view_labels) puts each
// sweep label under its sphere, and the painter (image/label_painter) draws
// text inside its box and nowhere else.

#include "gl_test_environment.hpp"
#include "row_major_index.hpp"

#include "labels/label_painter.hpp"
#include "labels/number_text.hpp"
#include "labels/view_labels.hpp"
#include "labels/window_placement.hpp"
#include "render/offscreen_render.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace lightlab {
namespace {

using testing::rowMajorIndex;
using testing::sharedRenderer;

const LabelPainter& painter() {
  static const LabelPainter p = [] {
    std::string error;
    auto loaded = LabelPainter::load(labelFontPath(), &error);
    if (!loaded) {
      ADD_FAILURE() << error;
      std::abort();
    }
    return *loaded;
  }();
  return p;
}

RgbaImage grey(int width, int height, std::uint8_t value = 128) {
  return RgbaImage{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width * height) * 4, value)};
}

int at(const RgbaImage& image, int x, int y, int c = 0) {
  return image.pixels[rowMajorIndex(x, y, image.width) * 4 + static_cast<std::size_t>(c)];
}

// The pixels that differ between two images of one size, as a bounding box.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};
Box changedBox(const RgbaImage& a, const RgbaImage& b, int fromX = 0, int fromY = 0, int toX = -1, int toY = -1) {
  Box box;
  for (int y = fromY; y < (toY < 0 ? a.height : toY); ++y) {
    for (int x = fromX; x < (toX < 0 ? a.width : toX); ++x) {
      for (int c = 0; c < 3; ++c) {
        if (at(a, x, y, c) != at(b, x, y, c)) {
          box.x0 = std::min(box.x0, x);
          box.y0 = std::min(box.y0, y);
          box.x1 = std::max(box.x1, x);
          box.y1 = std::max(box.y1, y);
        }
      }
    }
  }
  return box;
}

TEST(LabelPainter, DrawsTextOnADarkBoxAndNothingOutsideIt) {
  const RgbaImage before = grey(240, 60);
  RgbaImage image = before;
  const float height = 20.0f;
  const float width = painter().width("α = 10", height);
  ASSERT_GT(width, 30.0f);
  painter().paint(image, std::vector<ViewLabel>{{{40.0f, 15.0f}, "α = 10", 0xFFFFFFFFu, LabelAlign::Left}}, height);
  const Box box = changedBox(before, image);
  ASSERT_FALSE(box.empty());
  // The box: 3 px either side of the text, 1 px above and below the line.
  EXPECT_NEAR(box.x0, 37, 1);
  EXPECT_NEAR(box.x1, 40.0f + width + 3.0f, 1.5f);
  EXPECT_NEAR(box.y0, 14, 1);
  EXPECT_NEAR(box.y1, 15 + 20 + 1, 1.5f);
  int text = 0, dark = 0;
  for (int y = box.y0; y <= box.y1; ++y) {
    for (int x = box.x0; x <= box.x1; ++x) {
      text += at(image, x, y) > 200 ? 1 : 0;
      dark += at(image, x, y) < 60 ? 1 : 0;
    }
  }
  EXPECT_GT(text, 40) << "the glyphs are white";
  EXPECT_GT(dark, 200) << "the box darkens what is behind the text";
  // The label's colour is used: a red label has red but no green glyphs.
  RgbaImage red = grey(240, 60, 0);
  painter().paint(red, std::vector<ViewLabel>{{{40.0f, 15.0f}, "n", 0xFF0000FFu, LabelAlign::Left}}, height);
  int redPixels = 0;
  for (std::size_t i = 0; i < red.pixels.size(); i += 4) {
    redPixels += red.pixels[i] > 200 ? 1 : 0;
    EXPECT_EQ(red.pixels[i + 1], 0);
  }
  EXPECT_GT(redPixels, 10);
}

TEST(LabelPainter, WiderTextForMoreDigitsAndLabelsKeptInsideTheImage) {
  EXPECT_GT(painter().width("α = 1000", 20.0f), painter().width("α = 1", 20.0f) + 20.0f);
  EXPECT_NEAR(painter().width("α = 10", 40.0f), 2.0f * painter().width("α = 10", 20.0f), 1.0f);
  const RgbaImage before = grey(200, 80);
  RgbaImage centred = before;
  painter().paint(centred, std::vector<ViewLabel>{{{100.0f, 20.0f}, "e = 5", 0xFFFFFFFFu, LabelAlign::Centre}}, 20);
  const Box c = changedBox(before, centred);
  EXPECT_NEAR((c.x0 + c.x1) * 0.5, 100.0, 1.5);
  // Off the left and the bottom edge: moved in, whole.
  RgbaImage clamped = before;
  painter().paint(clamped, std::vector<ViewLabel>{{{-50.0f, 75.0f}, "α = 1", 0xFFFFFFFFu, LabelAlign::Left}}, 20);
  const Box k = changedBox(before, clamped);
  EXPECT_EQ(k.x0, 0);
  EXPECT_EQ(k.y1, 79);
  EXPECT_GT(k.x1, 30);
}

TEST(LabelPainter, DividerIsAThinLineDownTheWholeImage) {
  const RgbaImage before = grey(100, 40, 0);
  RgbaImage image = before;
  paintDivider(image, 50.0f, 2.0f, 0xC8FFFFFFu);
  const Box box = changedBox(before, image);
  EXPECT_EQ(box.x0, 49);
  EXPECT_EQ(box.x1, 50);
  EXPECT_EQ(box.y0, 0);
  EXPECT_EQ(box.y1, 39);
  EXPECT_EQ(at(image, 49, 20), 200);  // white at 200/255 over black
}

TEST(LabelPainter, MissingOrBrokenFontIsAClearError) {
  std::string error;
  EXPECT_FALSE(LabelPainter::load("no-such-font.ttf", &error));
  EXPECT_NE(error.find("no-such-font.ttf"), std::string::npos) << error;
  EXPECT_NE(error.find("fonts-dejavu-core"), std::string::npos) << error;
  const std::filesystem::path text =
      std::filesystem::temp_directory_path() / ("lightlab-not-a-font-" + std::to_string(::getpid()) + ".ttf");
  std::ofstream(text) << "this is text, not a font";
  EXPECT_FALSE(LabelPainter::load(text, &error));
  EXPECT_NE(error.find("not a TrueType font"), std::string::npos) << error;
  std::filesystem::remove(text);
}

// A translation's characters DejaVu lacks (the split captions in Chinese)
// come from Noto Sans CJK SC at DejaVu's em size, not as "missing" boxes.
TEST(LabelPainter, ChineseCharactersAreDrawnFromTheCjkFace) {
  if (!std::filesystem::exists(labelFallbackFont().file)) {
    GTEST_SKIP() << labelFallbackFont().file << " is missing (Debian's fonts-noto-cjk)";
  }
  std::string error;
  auto painter = LabelPainter::load(labelFontPath(), &error);
  ASSERT_TRUE(painter) << error;
  const std::string chinese = "逐顶点";
  EXPECT_TRUE(painter->lacksGlyphs(chinese)) << "DejaVu Sans has no Chinese";
  const float height = 28.0f;
  const float width = painter->width(chinese, height);  // loads the face the text needs
  EXPECT_FALSE(painter->lacksGlyphs(chinese));
  // Three ideographs, each about one em wide (DejaVu's em: 28 / 1.164 ≈ 24 pixels).
  EXPECT_GT(width, 3.0f * 20.0f);
  EXPECT_LT(width, 3.0f * 28.0f);
  // Drawn, they differ from the box the font draws for a character it lacks.
  const RgbaImage before = grey(200, 60, 0);
  RgbaImage drawn = before, boxes = before;
  const ViewLabel label{{10.0f, 10.0f}, chinese, 0xFFFFFFFFu, LabelAlign::Left};
  painter->paint(drawn, std::span(&label, 1), height);
  auto alone = LabelPainter::load(labelFontPath(), &error);
  const ViewLabel missing{{10.0f, 10.0f}, "\uFFFF\uFFFF\uFFFF", 0xFFFFFFFFu, LabelAlign::Left};
  alone->paint(boxes, std::span(&missing, 1), height);
  EXPECT_NE(drawn.pixels, boxes.pixels);
  EXPECT_NE(drawn.pixels, before.pixels);
}

// The sweep's labels: one per sphere with its α, centred under the sphere's
// centre as drawn.
TEST(ViewLabels, EachSweepSphereIsLabelledWithItsExponentUnderIt) {
  const Scene sweep = *findBuiltinScene("shininess-sweep");
  MeshLibrary meshes;
  const Viewport viewport{1000, 400};
  const Camera camera = effectiveCamera(sweep, meshes, ".", viewport.aspect());
  const std::vector<ViewLabel> labels = exponentLabels(sweep, camera, viewport);
  ASSERT_EQ(labels.size(), sweep.objects.size());
  const char* expected[] = {"α = 1",  "α = 2",   "α = 5",   "α = 10",  "α = 20",
                            "α = 50", "α = 100", "α = 200", "α = 500", "α = 1000"};
  ASSERT_EQ(labels.size(), std::size(expected));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(labels[i].text, expected[i]);
    EXPECT_EQ(labels[i].align, LabelAlign::Centre);
    const glm::vec3 centre(sweep.objects[i].modelMatrix() * glm::vec4(0, 0, 0, 1));
    const glm::vec3 p = project(camera, viewport, centre);
    EXPECT_NEAR(labels[i].at.x, p.x, 3.0f) << expected[i];
    EXPECT_GT(labels[i].at.y, p.y + 10.0f) << expected[i] << " is not under its sphere";
  }
  Scene blinn = *findBuiltinScene("shininess-sweep-blinn");
  const std::vector<float> from{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
  const auto matched = exponentLabels(blinn, camera, viewport, from);
  ASSERT_EQ(matched.size(), from.size());
  EXPECT_EQ(matched[3].text.rfind("e' = ", 0), 0u) << matched[3].text;
  EXPECT_NE(matched[3].text.find("(α 10)"), std::string::npos) << matched[3].text;
  EXPECT_EQ(exponentLabels(blinn, camera, viewport)[3].text.rfind("e = ", 0), 0u);
}

// The handout image (two rows of five spheres): painting the labels over the
// rendered sweep changes pixels under each sphere, never the sphere itself.
TEST(ViewLabels, PaintedSweepKeepsTheSpheresAndAddsTheLabelsBelow) {
  const Scene sweep = *findBuiltinScene("shininess-sweep");
  MeshLibrary meshes;
  const Viewport viewport{1000, 400};
  std::string error;
  const auto plain =
      renderOffscreen(*sharedRenderer(), sweep, meshes, ".", viewport.width, viewport.height, {}, nullptr, &error);
  ASSERT_TRUE(plain) << error;
  const Camera camera = effectiveCamera(sweep, meshes, ".", viewport.aspect());
  const auto labels = exponentLabels(sweep, camera, viewport);
  RgbaImage labelled = *plain;
  painter().paint(labelled, labels, defaultLabelHeight(viewport.height));
  for (std::size_t i = 0; i < sweep.objects.size(); ++i) {
    const glm::vec3 centre =
        project(camera, viewport, glm::vec3(sweep.objects[i].modelMatrix() * glm::vec4(0, 0, 0, 1)));
    const int cx = static_cast<int>(centre.x);
    const int half = static_cast<int>(std::lround(labels[i].at.y - centre.y));
    // From the sphere's top down to the label: the sphere as rendered.
    const int top = static_cast<int>(centre.y) - half;
    EXPECT_TRUE(changedBox(*plain, labelled, cx - half, top, cx + half, static_cast<int>(labels[i].at.y) - 2).empty())
        << "sphere " << i << " was painted over";
    // The label itself: a band of changed pixels under the sphere.
    const Box box = changedBox(*plain, labelled, cx - half, static_cast<int>(labels[i].at.y) - 2, cx + half,
                               std::min(viewport.height, static_cast<int>(labels[i].at.y) + 30));
    EXPECT_FALSE(box.empty()) << "no label under sphere " << i;
  }
}

// ---- Layout: labels side by side never touch, none leaves the view --------

bool intersects(const LabelBox& a, const LabelBox& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

std::vector<LabelBox> placedBoxes(const std::vector<ViewLabel>& labels, float height, glm::vec2 view) {
  std::vector<LabelBox> boxes;
  boxes.reserve(labels.size());
  for (const ViewLabel& label : labels) {
    boxes.push_back(labelBox(placeLabel(label, painter().width(label.text, height), height, view)));
  }
  return boxes;
}

// The split view's captions as the viewer writes them (ui/teach_panels.cpp),
// the longest first: at every view width from a phone to 4K, at the viewer's
// label heights for UI scales 1, 1.5 and 2 (and 2 on a 2× monitor), and for
// dividers from edge to edge, each caption stays in its own half and inside
// the view. (Before the captions had a width limit, presentation mode at
// 1280×720 drew "Phong  α = 32" under "Blinn-Phong  e = 128.7 (matched)".)
TEST(ViewLabels, SplitCaptionsStayInTheirHalfAtAnyViewSizeAndUiScale) {
  const std::pair<const char*, const char*> captions[] = {
      {"Phong  α = 32", "Blinn-Phong  e = 128.7 (matched)"},
      {"Per vertex (Gouraud)", "Per fragment (Phong shading)"},
  };
  int checked = 0;
  for (const float viewWidth : {200.0f, 320.0f, 480.0f, 640.0f, 738.0f, 880.0f, 1000.0f, 1520.0f, 1920.0f, 3840.0f}) {
    for (const float uiScale : {1.0f, 1.5f, 2.0f, 4.0f}) {
      const float height = 16.0f * 1.4f * uiScale;  // viewLabelHeight() at that scale
      const glm::vec2 view(viewWidth, viewWidth * 9.0f / 16.0f);
      const Viewport viewport{static_cast<int>(view.x), static_cast<int>(view.y)};
      for (const float divider : {0.0f, 0.03f, 0.1f, 0.25f, 0.4f, 0.5f, 0.6f, 0.75f, 0.9f, 0.97f, 1.0f}) {
        for (const auto& [left, right] : captions) {
          const auto labels = splitCaptions(left, right, divider, viewport, height);
          const auto boxes = placedBoxes(labels, height, view);
          const float x = divider * view.x;
          const std::string where = std::to_string(static_cast<int>(view.x)) + " wide, scale " +
                                    std::to_string(uiScale) + ", divider " + std::to_string(divider);
          for (std::size_t i = 0; i < boxes.size(); ++i) {
            EXPECT_GE(boxes[i].min.x, 0.0f) << labels[i].text << ", " << where;
            EXPECT_LE(boxes[i].max.x, view.x) << labels[i].text << ", " << where;
            EXPECT_GE(boxes[i].min.y, 0.0f) << labels[i].text << ", " << where;
            EXPECT_LE(boxes[i].max.y, view.y) << labels[i].text << ", " << where;
            if (labels[i].align == LabelAlign::Right) {
              EXPECT_LE(boxes[i].max.x, x) << labels[i].text << " crosses the divider, " << where;
            } else {
              EXPECT_GE(boxes[i].min.x, x) << labels[i].text << " crosses the divider, " << where;
            }
            for (std::size_t j = i + 1; j < boxes.size(); ++j) {
              EXPECT_FALSE(intersects(boxes[i], boxes[j]))
                  << labels[i].text << " / " << labels[j].text << ", " << where;
            }
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 10 * 4 * 11 * 2);
}

// Shrinking is for when there is no room, not a habit: a caption that fits
// its half keeps the full height, and in presentation mode at 1280×720 (a
// view about 900 pixels wide at UI scale 1.5) both captions are still at
// least 60 % of it.
TEST(ViewLabels, SplitCaptionsKeepTheirSizeWhenTheyFitAndStayReadableInPresentationMode) {
  const float normal = 16.0f * 1.4f;
  const glm::vec2 wide(1500.0f, 800.0f);
  for (const ViewLabel& label :
       splitCaptions("Phong  α = 32", "Blinn-Phong  e = 128.7 (matched)", 0.5f, Viewport{1500, 800}, normal)) {
    EXPECT_FLOAT_EQ(placeLabel(label, painter().width(label.text, normal), normal, wide).height, normal) << label.text;
  }
  const float presentation = normal * 1.5f;
  const glm::vec2 view(900.0f, 690.0f);
  const auto labels =
      splitCaptions("Phong  α = 32", "Blinn-Phong  e = 128.7 (matched)", 0.5f, Viewport{900, 690}, presentation);
  ASSERT_EQ(labels.size(), 2u);
  for (const ViewLabel& label : labels) {
    EXPECT_GE(placeLabel(label, painter().width(label.text, presentation), presentation, view).height,
              0.6f * presentation)
        << label.text;
  }
  // A sliver of a half gets no caption rather than an unreadable one.
  EXPECT_EQ(splitCaptions("Phong  α = 32", "Blinn-Phong", 0.01f, Viewport{900, 690}, presentation).size(), 1u);
}

// The painter draws a label at the size placeLabel gives it: a caption too
// long for its room is painted inside that room.
TEST(LabelPainter, PaintsALabelTooWideForItsRoomSmallerInsideIt) {
  const RgbaImage before = grey(400, 60, 0);
  RgbaImage image = before;
  const ViewLabel label{{10.0f, 10.0f}, "Blinn-Phong  e = 128.7 (matched)", 0xFFFFFFFFu, LabelAlign::Left, 150.0f};
  ASSERT_GT(painter().width(label.text, 30.0f), 300.0f);
  painter().paint(image, std::vector<ViewLabel>{label}, 30.0f);
  const Box box = changedBox(before, image);
  ASSERT_FALSE(box.empty());
  EXPECT_GE(box.x0, 6);
  EXPECT_LE(box.x1, 10 + 150 + 4);
}

// A sweep in a narrow view: the labels under neighbouring spheres shrink
// rather than run into each other.
TEST(ViewLabels, SweepLabelsNeverOverlapInANarrowView) {
  const Scene sweep = *findBuiltinScene("shininess-sweep");
  MeshLibrary meshes;
  for (const int width : {300, 420, 640, 1000}) {
    const Viewport viewport{width, width * 2 / 5};
    const Camera camera = effectiveCamera(sweep, meshes, ".", viewport.aspect());
    const float height = 16.0f * 1.4f * 1.5f;
    const auto labels = exponentLabels(sweep, camera, viewport);
    const auto boxes = placedBoxes(labels, height, glm::vec2(viewport.width, viewport.height));
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        EXPECT_FALSE(intersects(boxes[i], boxes[j])) << labels[i].text << " / " << labels[j].text << ", " << width;
      }
    }
  }
}

// ---- Teach windows open beside the objects ---------------------------------

// The default sphere's layouts, measured in the viewer: at 1920×1080 there is
// room right of the sphere, so windows go against the view's right edge,
// one under the other; at 1280×720 there is none in the view, so a window
// goes left of the sphere (over the sidebar) rather than over it.
TEST(WindowPlacement, BesideTheObjectsAgainstTheRightEdgeAndStacked) {
  WindowPlacementInput in;
  in.screen = {0, 0, 1920, 1080};
  in.view = {400, 24, 1920, 1080};
  in.objects = {760, 150, 1560, 950};
  in.margin = 8;
  const ScreenRect first = placeWindow(in, 340, 400);
  EXPECT_EQ(overlapArea(first, in.objects), 0.0f);
  EXPECT_FLOAT_EQ(first.x1, 1920 - 8);
  EXPECT_FLOAT_EQ(first.y0, 24 + 8);
  in.others.push_back(first);
  const ScreenRect second = placeWindow(in, 340, 300);
  EXPECT_EQ(overlapArea(second, in.objects), 0.0f);
  EXPECT_EQ(overlapArea(second, first), 0.0f);
  EXPECT_FLOAT_EQ(second.x1, 1920 - 8) << "stacked in the same column";
  EXPECT_GE(second.y0, first.y1 + 8);
  // Split captions keep the top row.
  in.others.clear();
  in.reservedTop = 40;
  EXPECT_GE(placeWindow(in, 340, 300).y0, 24 + 40);
}

// The labels over the view count as the objects do: a window keeps off the
// probe's angle line at the view's bottom and a split caption at its top.
TEST(WindowPlacement, KeepsOffTheLabels) {
  WindowPlacementInput in;
  in.screen = {0, 0, 1920, 1080};
  in.view = {400, 24, 1920, 1080};
  in.objects = {760, 150, 1560, 950};
  in.margin = 8;
  in.labels = {{1580, 30, 1900, 60}, {410, 1030, 900, 1070}};
  for (const float height : {300.0f, 900.0f}) {
    const ScreenRect r = placeWindow(in, 340, height);
    for (const ScreenRect& l : in.labels) {
      EXPECT_EQ(overlapArea(r, l), 0.0f) << height;
    }
    EXPECT_EQ(overlapArea(r, in.objects), 0.0f) << height;
  }
}

TEST(WindowPlacement, NeverOverTheObjectsWhileAnyPlaceAvoidsThem) {
  WindowPlacementInput in;
  in.screen = {0, 0, 1280, 720};
  in.view = {400, 24, 1280, 720};
  in.objects = {628, 160, 1052, 585};
  in.margin = 8;
  for (const float width : {200.0f, 432.0f, 560.0f}) {
    const ScreenRect r = placeWindow(in, width, 420);
    EXPECT_EQ(overlapArea(r, in.objects), 0.0f) << width;
    EXPECT_GE(r.x0, 0.0f);
    EXPECT_LE(r.x1, 1280.0f);
    EXPECT_LE(r.y1, 720.0f);
  }
  // Above or below the object counts as beside it: a low wide window fits
  // under the sphere inside the view.
  const ScreenRect low = placeWindow(in, 700, 100);
  EXPECT_EQ(overlapArea(low, in.objects), 0.0f);
  EXPECT_GE(low.x0, 400.0f) << "in the view, not over the sidebar";
  // When every place covers the objects, the least covered one, on screen.
  in.objects = {0, 0, 1280, 700};
  const ScreenRect forced = placeWindow(in, 400, 300);
  EXPECT_GE(forced.x0, 0.0f);
  EXPECT_LE(forced.x1, 1280.0f);
  EXPECT_LE(forced.y1, 720.0f);
  EXPECT_LT(overlapArea(forced, in.objects), 400.0f * 300.0f);
}

// ---- Numbers: never "-0.000" ----------------------------------------------

std::string printed(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

TEST(NumberText, ValuesThatRoundToZeroPrintWithoutASign) {
  EXPECT_EQ(printed("%.3f", displayed(-0.0, 3)), "0.000");
  EXPECT_EQ(printed("%.3f", displayed(-0.0004, 3)), "0.000");
  EXPECT_EQ(printed("%.3f", displayed(-0.0004f, 3)), "0.000");
  EXPECT_EQ(printed("%8.3f", displayed(-0.0f, 3)), "   0.000");
  EXPECT_EQ(printed("%.1f", displayed(-0.04, 1)), "0.0");
  EXPECT_EQ(printed("%.4g", displayedG(-0.0)), "0");
  // What is not zero at that precision keeps its sign and value.
  EXPECT_EQ(printed("%.3f", displayed(-0.0006, 3)), "-0.001");
  EXPECT_EQ(printed("%.3f", displayed(-2.5, 3)), "-2.500");
  EXPECT_EQ(printed("%.3f", displayed(0.0004, 3)), "0.000");
  EXPECT_EQ(printed("%.4g", displayedG(-1e-9)), "-1e-09");
  // printf alone does print the sign: the helper is what makes the difference.
  EXPECT_EQ(printed("%.3f", -0.0004), "-0.000");
}

}  // namespace
}  // namespace lightlab

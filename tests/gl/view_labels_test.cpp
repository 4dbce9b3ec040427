// Labels in exported images: the layout (render/view_labels) puts each
// sweep label under its sphere, and the painter (image/label_painter) draws
// text inside its box and nowhere else.

#include "gl_test_environment.hpp"
#include "row_major_index.hpp"

#include "labels/label_painter.hpp"
#include "labels/number_text.hpp"
#include "labels/view_labels.hpp"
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

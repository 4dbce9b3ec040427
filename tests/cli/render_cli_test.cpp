// `lightlab render` as a user runs it: exit codes, messages, files written
// or not written, scene chunks in PNGs, overrides and sweeps.

#include "image/png_file.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene_json.hpp"

#include "cli/run_lightlab.hpp"

#include <gtest/gtest.h>

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

using cli_test::run;
using cli_test::RunResult;
using cli_test::slurp;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("lightlab-cli-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  fs::path write(const std::string& name, const std::string& text) {
    fs::path p = m_dir / name;
    std::ofstream(p) << text;
    return p;
  }
  std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }
  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(m_dir))
      out.push_back(e.path().filename());
    return out;
  }

  fs::path m_dir;
};

TEST_F(RenderCli, HelpAndVersionFollowCli11Conventions) {
  RunResult help = run("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("render"), std::string::npos);
  RunResult renderHelp = run("render --help");
  EXPECT_EQ(renderHelp.exitCode, 0);
  EXPECT_NE(renderHelp.output.find("--sweep"), std::string::npos);
  EXPECT_NE(renderHelp.output.find("--set"), std::string::npos);
  RunResult version = run("--version");
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_NE(version.output.find("lightlab "), std::string::npos);
}

TEST_F(RenderCli, BadUsageExitsWith2) {
  EXPECT_EQ(run("render").exitCode, 2);                  // no scene, no -o
  EXPECT_EQ(run("render builtin:default").exitCode, 2);  // no -o
  EXPECT_EQ(run("render builtin:default -o x.png --frobnicate").exitCode, 2);
  EXPECT_EQ(run("render builtin:default -o " + q(m_dir / "x.png") + " --width 0").exitCode, 2);
  EXPECT_EQ(run("render builtin:default -o " + q(m_dir / "x.png") + " --set nonsense").exitCode, 2);
  EXPECT_TRUE(files().empty());
}

TEST_F(RenderCli, WritesDefaultSizePngWithSceneChunk) {
  const fs::path out = m_dir / "default.png";
  RunResult r = run("render builtin:default -o " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const PngReadResult png = readPng(out);
  ASSERT_TRUE(png.image) << png.error;
  EXPECT_EQ(png.image->width, 1280);
  EXPECT_EQ(png.image->height, 720);
  ASSERT_TRUE(png.sceneJson);
  const SceneParseResult scene = parseScene(*png.sceneJson, "chunk");
  ASSERT_TRUE(scene.ok()) << scene.describe();
  EXPECT_EQ(*scene.scene, defaultScene());
  // Only the finished file is left: no temporary next to it.
  EXPECT_EQ(files().size(), 1u);
}

TEST_F(RenderCli, RendersAreDeterministic) {
  ASSERT_EQ(run("render builtin:two-lights-torus -o " + q(m_dir / "a.png") + " --width 320 --height 240").exitCode, 0);
  ASSERT_EQ(run("render builtin:two-lights-torus -o " + q(m_dir / "b.png") + " --width 320 --height 240").exitCode, 0);
  EXPECT_EQ(slurp(m_dir / "a.png"), slurp(m_dir / "b.png"));
}

TEST_F(RenderCli, PngRestoresItsScene) {
  const fs::path first = m_dir / "first.png";
  ASSERT_EQ(run("render builtin:slides-point-lighted-cube -o " + q(first) +
                " --width 320 --height 240 --set 'objects[0].material.kd=[0,1,0]'")
                .exitCode,
            0);
  const fs::path again = m_dir / "again.png";
  RunResult r = run("render " + q(first) + " -o " + q(again) + " --width 320 --height 240");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const PngReadResult a = readPng(first), b = readPng(again);
  ASSERT_TRUE(a.image && b.image);
  EXPECT_EQ(a.image->pixels, b.image->pixels);
  EXPECT_EQ(a.sceneJson, b.sceneJson);
  const SceneParseResult restored = parseScene(*b.sceneJson, "chunk");
  ASSERT_TRUE(restored.ok()) << restored.describe();
  EXPECT_EQ(restored.scene->objects[0].material.kd, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST_F(RenderCli, PngWithoutSceneChunkIsAClearError) {
  // A plain PNG written with libpng directly, no text chunks.
  const fs::path plain = m_dir / "plain.png";
  FILE* f = std::fopen(plain.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 1, 1, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_byte row[3] = {1, 2, 3};
  png_write_row(png, row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  RunResult r = run("render " + q(plain) + " -o " + q(m_dir / "out.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("plain.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lightlab:scene"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(m_dir / "out.png"));
}

TEST_F(RenderCli, BadSceneNamesFileKeyPathAndExpectation) {
  const fs::path scene = write("typo.json", R"({"objects": [{"material": {"shinines": 5}}]})");
  RunResult r = run("render " + q(scene) + " -o " + q(m_dir / "out.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("typo.json: objects[0].material.shinines: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(m_dir / "out.png"));

  const fs::path range = write("range.json", R"({"objects": [{"material": {"shininess": 20000}}]})");
  r = run("render " + q(range) + " -o " + q(m_dir / "out.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("objects[0].material.shininess: expected a number at least 0 and at most 10000"),
            std::string::npos)
      << r.output;

  const fs::path broken = write("broken.json", "{\n  \"version\": 1,\n  oops\n}");
  r = run("render " + q(broken) + " -o " + q(m_dir / "out.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("broken.json: line 3"), std::string::npos) << r.output;

  r = run("render " + q(m_dir / "missing.json") + " -o " + q(m_dir / "out.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("missing.json: no such file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(m_dir / "out.png"));
}

TEST_F(RenderCli, UnwritableOrMissingOutputFolderFailsWithoutPartialFile) {
  // /proc/self exists but accepts no new files, even for root.
  RunResult r = run("render builtin:default -o /proc/self/lightlab-test.png --width 64 --height 48");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("/proc/self/lightlab-test.png: cannot write"), std::string::npos) << r.output;

  r = run("render builtin:default -o " + q(m_dir / "no-such-folder" / "x.png") + " --width 64 --height 48");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;

  r = run("render builtin:default builtin:two-lights-torus -o " + q(m_dir / "missing-folder/"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("output folder"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(RenderCli, SeveralScenesIntoOneFolder) {
  RunResult r =
      run("render builtin:default builtin:slides-point-lighted-cube -o " + q(m_dir) + " --width 160 --height 120");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(m_dir / "default.png"));
  EXPECT_TRUE(fs::exists(m_dir / "slides-point-lighted-cube.png"));
}

TEST_F(RenderCli, OneBadSceneAmongGoodOnesStillWritesTheGoodOnes) {
  const fs::path bad = write("bad.json", R"({"lights": []})");
  RunResult r = run("render builtin:default " + q(bad) + " -o " + q(m_dir) + " --width 160 --height 120");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bad.json: lights: expected 1 to 8 lights, got 0"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(m_dir / "default.png"));
  EXPECT_FALSE(fs::exists(m_dir / "bad.png"));
}

// Counts pixels brighter than `threshold` in every channel: the highlight.
int highlightPixels(const fs::path& file, int threshold) {
  const PngReadResult png = readPng(file);
  int count = 0;
  for (std::size_t i = 0; png.image && i < png.image->pixels.size(); i += 4) {
    const auto& p = png.image->pixels;
    count += p[i] > threshold && p[i + 1] > threshold && p[i + 2] > threshold;
  }
  return count;
}

TEST_F(RenderCli, SweepWritesOneImagePerValueAndHighlightShrinks) {
  RunResult r = run("render builtin:default --sweep 'objects[0].material.shininess=5,50,500' -o " + q(m_dir) +
                    " --width 320 --height 240");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const int broad = highlightPixels(m_dir / "default-shininess-5.png", 200);
  const int medium = highlightPixels(m_dir / "default-shininess-50.png", 200);
  const int sharp = highlightPixels(m_dir / "default-shininess-500.png", 200);
  EXPECT_GT(broad, medium);
  EXPECT_GT(medium, sharp);
  EXPECT_GT(sharp, 0);
  const PngReadResult png = readPng(m_dir / "default-shininess-50.png", false);
  ASSERT_TRUE(png.sceneJson);
  EXPECT_EQ(parseScene(*png.sceneJson, "chunk").scene->objects[0].material.shininess, 50.0f);
}

// The handout: --labels writes α under each sphere of the sweep; the upper
// part of the image (the spheres) is the same as without labels, the band
// under them is not. The PNG still restores the scene.
TEST_F(RenderCli, LabelsWriteTheSweepExponentsUnderTheSpheres) {
  const std::string size = " --width 800 --height 320";
  RunResult r = run("render builtin:shininess-sweep -o " + q(m_dir / "plain.png") + size);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = run("render builtin:shininess-sweep --labels -o " + q(m_dir / "labelled.png") + size);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const PngReadResult plain = readPng(m_dir / "plain.png");
  const PngReadResult labelled = readPng(m_dir / "labelled.png");
  ASSERT_TRUE(plain.image && labelled.image);
  ASSERT_TRUE(labelled.sceneJson);
  EXPECT_TRUE(parseScene(*labelled.sceneJson, "chunk").ok());
  const RgbaImage& a = *plain.image;
  const RgbaImage& b = *labelled.image;
  std::vector<int> changedPerRow(static_cast<std::size_t>(a.height), 0);
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (a.pixels[i] != b.pixels[i]) {
      ++changedPerRow[i / 4 / static_cast<std::size_t>(a.width)];
    }
  }
  // The sweep is two rows of five spheres: two bands of changed rows, each
  // about a label high (defaultLabelHeight(320) ≈ 10 px), and between them
  // and above them the spheres untouched.
  std::vector<std::pair<int, int>> bands;  // first and last row
  for (int y = 0; y < a.height; ++y) {
    if (changedPerRow[static_cast<std::size_t>(y)] == 0) {
      continue;
    }
    if (bands.empty() || bands.back().second != y - 1) {
      bands.emplace_back(y, y);
    } else {
      bands.back().second = y;
    }
  }
  ASSERT_EQ(bands.size(), 2u) << "--labels should add one band of labels under each row of spheres";
  for (const auto& [first, last] : bands) {
    EXPECT_GE(last - first + 1, 9);
    EXPECT_LE(last - first + 1, 16);
  }
  EXPECT_GT(bands[0].first, a.height / 4) << "labels over the first row of spheres";
  // Five labels side by side: the busiest row crosses five boxes.
  const int busiest = *std::max_element(changedPerRow.begin(), changedPerRow.end());
  EXPECT_GT(busiest, 5 * 20);
}

TEST_F(RenderCli, SetOverridesAreValidatedLikeFiles) {
  RunResult r = run("render builtin:default --set 'lighting.model=blinn-phong' -o " + q(m_dir / "b.png") +
                    " --width 64 --height 48");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(parseScene(*readPng(m_dir / "b.png", false).sceneJson, "chunk").scene->lighting.model,
            LightingModel::BlinnPhong);
  r = run("render builtin:default --set 'lighting.model=blinn' -o " + q(m_dir / "c.png"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("lighting.model: expected one of \"phong\", \"blinn-phong\", got \"blinn\""),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(m_dir / "c.png"));
}

TEST_F(RenderCli, SlideSceneShowsTheRedCubeOfTheSlides) {
  const fs::path out = m_dir / "slide.png";
  ASSERT_EQ(run("render builtin:slides-point-lighted-cube -o " + q(out) + " --width 400 --height 300").exitCode, 0);
  const PngReadResult png = readPng(out);
  ASSERT_TRUE(png.image);
  // The centre of the image shows the cube: pure red shades (k_d = k_a = red), no green or blue.
  const auto centre = static_cast<std::size_t>((150 * 400 + 200) * 4);
  EXPECT_GT(png.image->pixels[centre], 50);
  EXPECT_EQ(png.image->pixels[centre + 1], 0);
  EXPECT_EQ(png.image->pixels[centre + 2], 0);
  // The corner is the black background.
  EXPECT_EQ(png.image->pixels[0], 0);
}

}  // namespace
}  // namespace lightlab

// `lightlab render --animate/--orbit` as a user runs it: what the files hold
// (decoded with libavformat/libavcodec), that frames are the still renders
// of their values, and that bad input exits with its reason and leaves
// nothing behind.

#include "decoded_video.hpp"
#include "image/png_file.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene_json.hpp"

#include "cli/run_lightlab.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using test::DecodedVideo;
using test::decodeVideo;
using test::psnr;

constexpr const char* kSize = " --width 160 --height 96";
constexpr const char* kShininess = "objects[0].material.shininess";

using cli_test::run;
using cli_test::RunResult;
using cli_test::slurp;

// PSNR of a decoded frame against its still, printed so CI logs show the margin.
void expectPsnrAtLeast(const RgbaImage& frame, const RgbaImage& still, double minimum, const char* what) {
  const double db = psnr(frame, still);
  std::printf("  %s: PSNR %.1f dB (at least %.0f)\n", what, db, minimum);
  EXPECT_GE(db, minimum) << what;
}

class AnimatedExport : public ::testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': one folder, not two.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    m_dir = fs::temp_directory_path() / ("lightlab-video-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override {
    // LIGHTLAB_KEEP_TEST_OUTPUT=1 keeps the files, and each decoded video's
    // first, middle and last frames as PNGs, for a look at them.
    if (!std::getenv("LIGHTLAB_KEEP_TEST_OUTPUT")) {
      fs::remove_all(m_dir);
    }
  }
  std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }
  // Every name in the test's folder, hidden ones too.
  std::vector<std::string> files(const fs::path& folder) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(folder))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::vector<std::string> files() const { return files(m_dir); }

  // The still `lightlab render` gives for builtin:default with `sets`.
  RgbaImage still(const std::string& sets, const std::string& name) {
    const fs::path out = m_dir / (name + ".png");
    const RunResult r = run("render builtin:default" + std::string(kSize) + " " + sets + " -o " + q(out));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    PngReadResult png = readPng(out);
    EXPECT_TRUE(png.image) << png.error;
    return png.image ? *png.image : RgbaImage{};
  }

  DecodedVideo exported(const std::string& arguments, const fs::path& out) {
    const RunResult r = run("render builtin:default" + std::string(kSize) + " " + arguments + " -o " + q(out));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    DecodedVideo video = decodeVideo(out);
    EXPECT_EQ(video.error, "");
    if (std::getenv("LIGHTLAB_KEEP_TEST_OUTPUT") && !video.frames.empty()) {
      const std::size_t picks[] = {0, video.frames.size() / 2, video.frames.size() - 1};
      for (std::size_t i : picks) {
        writePngAtomically(out.string() + "-frame" + std::to_string(i) + ".png", video.frames[i], "{}");
      }
    }
    return video;
  }

  fs::path m_dir;
};

// ---- what the files hold -----------------------------------------------------

TEST_F(AnimatedExport, Mp4IsH264Yuv420pAtTheAskedSizeRateAndLengthWithTheStillsAtItsEnds) {
  const DecodedVideo v =
      exported("--animate 'objects[0].material.shininess=2..400:log' --frames 7 --fps 12", m_dir / "alpha.mp4");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixelFormat, "yuv420p");
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 96);
  ASSERT_EQ(v.frames.size(), 7u);
  EXPECT_NEAR(v.frameRate, 12.0, 1e-6);
  EXPECT_NEAR(v.streamRate, 12.0, 1e-6);
  expectPsnrAtLeast(v.frames.front(), still("--set objects[0].material.shininess=2", "first"), 40.0, "first frame");
  expectPsnrAtLeast(v.frames.back(), still("--set objects[0].material.shininess=400", "last"), 40.0, "last frame");
  EXPECT_EQ(files(), (std::vector<std::string>{"alpha.mp4", "first.png", "last.png"}));
}

TEST_F(AnimatedExport, WebmIsVp9AtTheAskedSizeRateAndLengthWithTheStillsAtItsEnds) {
  // The light's distance attenuation c from 0 to 0.05: the sphere darkens.
  const DecodedVideo v =
      exported("--animate 'lights[0].attenuation[2]=0..0.05' --frames 5 --fps 8", m_dir / "att.webm");
  EXPECT_EQ(v.codec, "vp9");
  EXPECT_EQ(v.pixelFormat, "yuv420p");
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 96);
  ASSERT_EQ(v.frames.size(), 5u);
  EXPECT_NEAR(v.frameRate, 8.0, 1e-6);
  expectPsnrAtLeast(v.frames.front(), still("--set 'lights[0].attenuation[2]=0'", "first"), 40.0, "first frame");
  expectPsnrAtLeast(v.frames.back(), still("--set 'lights[0].attenuation[2]=0.05'", "last"), 40.0, "last frame");
}

// Walks a GIF's blocks: whether it has a global colour table, how many
// images, and how many of those bring a local colour table of their own.
struct GifLayout {
  bool valid = false;
  bool globalTable = false;
  int images = 0;
  int localTables = 0;           ///< images that bring a colour table of their own
  int localTablesDiffering = 0;  ///< ... one that differs from the global table
};
std::set<std::string> colours(const std::string& table) {
  std::set<std::string> out;
  for (std::size_t k = 0; k + 3 <= table.size(); k += 3)
    out.insert(table.substr(k, 3));
  return out;
}
GifLayout gifLayout(const std::string& b) {
  GifLayout g;
  auto at = [&](std::size_t i) { return i < b.size() ? static_cast<unsigned char>(b[i]) : 0u; };
  if (b.size() < 13 || b.compare(0, 6, "GIF89a") != 0) {
    return g;
  }
  g.globalTable = (at(10) & 0x80) != 0;
  const std::size_t globalSize = g.globalTable ? std::size_t{3} * (2u << (at(10) & 7)) : 0u;
  const std::string global = b.substr(13, globalSize);
  std::size_t i = 13 + globalSize;
  auto skipSubBlocks = [&]() {
    while (i < b.size() && at(i) != 0)
      i += at(i) + 1u;
    ++i;
  };
  while (i < b.size()) {
    const unsigned block = at(i);
    if (block == 0x3B) {
      g.valid = true;
      return g;
    }
    if (block == 0x21) {
      i += 2;
      skipSubBlocks();
    } else if (block == 0x2C) {
      const unsigned flags = at(i + 9);
      ++g.images;
      i += 10;
      if (flags & 0x80) {
        ++g.localTables;
        const std::size_t size = std::size_t{3} * (2u << (flags & 7));
        if (colours(b.substr(i, size)) != colours(global)) {
          ++g.localTablesDiffering;
        }
        i += size;
      }
      ++i;  // LZW minimum code size
      skipSubBlocks();
    } else {
      return g;
    }
  }
  return g;
}

TEST_F(AnimatedExport, GifLoopsForeverWithOnePaletteAndTheStillsAtItsEnds) {
  const fs::path out = m_dir / "alpha.gif";
  const DecodedVideo v = exported("--animate 'objects[0].material.shininess=4..300:log' --frames 6 --fps 10", out);
  EXPECT_EQ(v.codec, "gif");
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 96);
  ASSERT_EQ(v.frames.size(), 6u);
  EXPECT_NEAR(v.frameRate, 10.0, 1e-6);  // 10 centiseconds a frame
  EXPECT_EQ(v.loop, 0);                  // NETSCAPE2.0 loop count 0: forever
  const GifLayout layout = gifLayout(slurp(out));
  EXPECT_TRUE(layout.valid);
  EXPECT_TRUE(layout.globalTable);
  EXPECT_EQ(layout.images, 6);
  // One palette for all: FFmpeg 5.1's GIF encoder repeats it as the first
  // image's local table (in another order: palettegen gave one colour
  // twice, and the global table holds it once); no image brings other colours.
  EXPECT_LE(layout.localTables, 1);
  EXPECT_EQ(layout.localTablesDiffering, 0);
  expectPsnrAtLeast(v.frames.front(), still("--set objects[0].material.shininess=4", "first"), 30.0, "first frame");
  expectPsnrAtLeast(v.frames.back(), still("--set objects[0].material.shininess=300", "last"), 30.0, "last frame");
}

TEST_F(AnimatedExport, LogSweepsMiddleFrameIsTheStillAtTheGeometricMean) {
  // 1..10000 in 5 frames: 1, 10, 100, 1000, 10000. The middle frame must
  // match α = 100 = √(1·10000), and not the arithmetic mean 5000.5.
  const DecodedVideo v =
      exported("--animate 'objects[0].material.shininess=1..10000:log' --frames 5 --fps 5", m_dir / "log.mp4");
  ASSERT_EQ(v.frames.size(), 5u);
  const double geometric = psnr(v.frames[2], still("--set objects[0].material.shininess=100", "geometric"));
  const double arithmetic = psnr(v.frames[2], still("--set objects[0].material.shininess=5000.5", "arithmetic"));
  EXPECT_GE(geometric, 40.0);
  EXPECT_GT(geometric, arithmetic + 3.0) << "geometric " << geometric << " dB, arithmetic " << arithmetic << " dB";
}

TEST_F(AnimatedExport, PngFramesAreTheStillsByteForByteAndCarryTheirScenes) {
  const fs::path folder = m_dir / "frames";
  fs::create_directories(folder);
  const RunResult r =
      run("render builtin:default" + std::string(kSize) +
          " --labels --animate 'objects[0].material.shininess=10..100' --frames 3 -o " + q(folder.string() + "/"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(files(folder), (std::vector<std::string>{"default-0000.png", "default-0001.png", "default-0002.png"}));
  const double values[] = {10, 55, 100};
  for (int i = 0; i < 3; ++i) {
    const fs::path frame = folder / ("default-000" + std::to_string(i) + ".png");
    const fs::path stillPng = m_dir / ("still" + std::to_string(i) + ".png");
    char set[64];
    std::snprintf(set, sizeof set, "%s=%g", kShininess, values[i]);
    ASSERT_EQ(
        run("render builtin:default" + std::string(kSize) + " --labels --set '" + set + "' -o " + q(stillPng)).exitCode,
        0);
    EXPECT_EQ(slurp(frame), slurp(stillPng)) << "frame " << i << " differs from the still with --set " << set;
    const PngReadResult png = readPng(frame, false);
    ASSERT_TRUE(png.sceneJson) << frame;
    const SceneParseResult scene = parseScene(*png.sceneJson, "chunk");
    ASSERT_TRUE(scene.ok()) << scene.describe();
    EXPECT_FLOAT_EQ(scene.scene->objects[0].material.shininess, static_cast<float>(values[i]));
  }
}

std::vector<Scene> frameScenes(const fs::path& folder, int frames) {
  std::vector<Scene> scenes;
  for (int i = 0; i < frames; ++i) {
    const PngReadResult png = readPng(folder / ("default-000" + std::to_string(i) + ".png"), false);
    EXPECT_TRUE(png.sceneJson) << i;
    const SceneParseResult scene = parseScene(png.sceneJson.value_or(""), "chunk");
    EXPECT_TRUE(scene.ok()) << scene.describe();
    scenes.push_back(scene.scene.value_or(Scene{}));
  }
  return scenes;
}

TEST_F(AnimatedExport, LightOrbitGoesOnceAroundTheObjectAtItsHeightAndDistance) {
  const fs::path folder = m_dir / "orbit";
  fs::create_directories(folder);
  ASSERT_EQ(run("render builtin:default" + std::string(kSize) + " --orbit light:0 --frames 4 -o " + q(folder)).exitCode,
            0);
  const std::vector<Scene> s = frameScenes(folder, 4);
  // builtin:default: a sphere at the origin, its light at (3, 4, 5).
  const glm::vec3 written = defaultScene().lights[0].position;
  EXPECT_EQ(s[0].lights[0].position, written);  // frame 0: the scene as written
  // A quarter turn a frame, counter-clockwise seen from above, about the
  // vertical through the sphere's centre: (x, z) → (z, −x).
  const glm::vec3 expected[] = {written,
                                {written.z, written.y, -written.x},
                                {-written.x, written.y, -written.z},
                                {-written.z, written.y, written.x}};
  const float radius = glm::length(glm::vec2(written.x, written.z));
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 p = s[i].lights[0].position;
    EXPECT_NEAR(p.x, expected[i].x, 1e-5f) << i;
    EXPECT_FLOAT_EQ(p.y, written.y) << i;
    EXPECT_NEAR(p.z, expected[i].z, 1e-5f) << i;
    EXPECT_NEAR(glm::length(glm::vec2(p.x, p.z)), radius, 1e-5f) << i;
    EXPECT_EQ(s[i].objects, s[0].objects);  // only the light moves
  }
}

TEST_F(AnimatedExport, CameraOrbitTurnsTheEyeOnceAboutTheTarget) {
  const fs::path folder = m_dir / "camera";
  fs::create_directories(folder);
  ASSERT_EQ(run("render builtin:default" + std::string(kSize) + " --orbit camera --frames 3 -o " + q(folder)).exitCode,
            0);
  const std::vector<Scene> s = frameScenes(folder, 3);
  const Camera c0 = s[0].camera;
  for (const Scene& scene : s) {
    EXPECT_NEAR(glm::distance(scene.camera.eye, c0.target), glm::distance(c0.eye, c0.target), 1e-4f);
    EXPECT_FLOAT_EQ(scene.camera.eye.y, c0.eye.y);
    EXPECT_EQ(scene.camera.target, c0.target);
    EXPECT_EQ(scene.lights, s[0].lights);  // only the eye moves
  }
  EXPECT_GT(glm::distance(s[1].camera.eye, c0.eye), 1.0f);
}

TEST_F(AnimatedExport, AnInterruptedExportLeavesNothing) {
  // A long export, interrupted (Ctrl+C) once its temporary file exists, that
  // is while frames are being encoded: it cancels, says so, exits 1 and
  // removes the temporary.
  const fs::path log = fs::temp_directory_path() / ("lightlab-video-interrupt-" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string("exec env -u DISPLAY '") + LIGHTLAB_BINARY + "' render builtin:default" +
                              kSize + " --orbit camera --frames 5000 -o " + q(m_dir / "long.mp4") + " >" + q(log) +
                              " 2>&1";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  bool writing = false;
  for (int i = 0; i < 600 && !writing; ++i) {  // up to 60 s on a busy machine
    for (const std::string& name : files())
      writing = writing || name.starts_with(".long.mp4.");
    if (!writing) {
      ::usleep(100 * 1000);
    }
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string output = slurp(log);
  fs::remove(log);
  EXPECT_TRUE(writing) << "the export never opened its temporary file:\n" << output;
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("interrupted; nothing written"), std::string::npos) << output;
  EXPECT_EQ(files(), std::vector<std::string>{});
}

// ---- bad input: exit code, message, nothing left behind ----------------------

struct BadAnimation {
  const char* name;
  std::string arguments;  // after "render builtin:default --width 160 --height 96"; OUT is the test folder
  int exitCode;
  const char* message;
};

class BadAnimationInput : public AnimatedExport, public ::testing::WithParamInterface<BadAnimation> {};

TEST_P(BadAnimationInput, ExitsWithItsReasonAndWritesNothing) {
  const BadAnimation& row = GetParam();
  std::string arguments = row.arguments;
  for (std::size_t at; (at = arguments.find("OUT/")) != std::string::npos;) {
    arguments.replace(at, 4, m_dir.string() + "/");
  }
  const std::string size = arguments.find("--width") == std::string::npos ? kSize : "";
  // A row that names its own input (builtin:...) goes first; the others animate builtin:default.
  const std::string input = arguments.starts_with("builtin:") ? "" : "builtin:default";
  const RunResult r = run("render " + input + size + " " + arguments);
  EXPECT_EQ(r.exitCode, row.exitCode) << r.output;
  EXPECT_NE(r.output.find(row.message), std::string::npos) << "expected '" << row.message << "' in:\n" << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{}) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BadAnimationInput,
    ::testing::Values(
        BadAnimation{"value_below_the_parameters_limit",
                     "--animate 'objects[0].material.shininess=-5..10' -o OUT/a.mp4", 1,
                     "objects[0].material.shininess"},
        BadAnimation{"value_above_the_parameters_limit",
                     "--animate 'objects[0].material.shininess=1..20000:log' -o OUT/a.gif", 1,
                     "objects[0].material.shininess"},
        BadAnimation{"reflectance_above_one", "--animate 'objects[0].material.kd[0]=0..1.5' -o OUT/a.webm", 1,
                     "objects[0].material.kd"},
        BadAnimation{"unknown_key", "--animate 'objects[0].material.shinyness=1..2' -o OUT/a.mp4", 1,
                     "objects[0].material.shinyness: unknown key"},
        BadAnimation{"log_from_zero", "--animate 'objects[0].material.shininess=0..100:log' -o OUT/a.mp4", 1,
                     "objects[0].material.shininess: :log needs FROM and TO greater than 0"},
        BadAnimation{"zero_frames", "--animate 'objects[0].material.shininess=1..2' --frames 0 -o OUT/a.mp4", 1,
                     "--frames 0"},
        BadAnimation{"zero_fps", "--animate 'objects[0].material.shininess=1..2' --fps 0 -o OUT/a.mp4", 1, "--fps 0"},
        BadAnimation{"unknown_extension", "--animate 'objects[0].material.shininess=1..2' -o OUT/a.avi", 1, "a.avi"},
        BadAnimation{"missing_folder", "--animate 'objects[0].material.shininess=1..2' -o OUT/missing/a.mp4", 1,
                     "missing/a.mp4: cannot write: folder"},
        BadAnimation{"missing_frames_folder", "--animate 'objects[0].material.shininess=1..2' -o OUT/missing/", 1,
                     "missing/' does not exist"},
        BadAnimation{"unwritable_folder",
                     "--animate 'objects[0].material.shininess=1..2' --frames 2 -o /proc/self/a.gif", 1,
                     "/proc/self/a.gif: cannot write"},
        BadAnimation{"odd_size_mp4",
                     "--animate 'objects[0].material.shininess=1..2' --width 161 --height 96 -o OUT/a.mp4", 1,
                     "a.mp4: H.264 (yuv420p) needs an even width and height, not 161x96"},
        BadAnimation{"no_such_light", "--orbit light:3 -o OUT/a.mp4", 1, "lights[3]: --orbit light:3: no such light"},
        BadAnimation{"malformed_animate", "--animate 'objects[0].material.shininess' -o OUT/a.mp4", 2,
                     "expected KEY=FROM..TO"},
        BadAnimation{"malformed_orbit", "--orbit sun -o OUT/a.mp4", 2, "expected light:K"},
        BadAnimation{"lesson_input", "builtin:lesson-lighting --orbit camera -o OUT/a.mp4", 2, "is a lesson"},
        BadAnimation{"frames_without_animation", "--frames 5 -o OUT/a.mp4", 2, "need --animate or --orbit"},
        BadAnimation{"sweep_and_animate",
                     "--sweep 'objects[0].material.shininess=1,2' --animate 'objects[0].material.shininess=1..2' -o "
                     "OUT/a.mp4",
                     2, "not both"}),
    [](const ::testing::TestParamInfo<BadAnimation>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace lightlab

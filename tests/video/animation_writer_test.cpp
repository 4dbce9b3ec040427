// video/animation_writer as the viewer will drive it: frames one at a time,
// then finish() or cancel(). A cancelled, failed or abandoned export leaves
// nothing behind; a finished one leaves exactly its file.

#include "video/animation_writer.hpp"
#include "decoded_video.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

RgbaImage gradient(int width, int height, int frame) {
  RgbaImage image{width, height, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.pixels[4 * (static_cast<std::size_t>(y) * width + x)];
      p[0] = static_cast<std::uint8_t>(x * 255 / width);
      p[1] = static_cast<std::uint8_t>(y * 255 / height);
      p[2] = static_cast<std::uint8_t>(frame * 40);
      p[3] = 255;
    }
  }
  return image;
}

struct FormatCase {
  const char* name;
  AnimationFormat format;
  const char* output;  // relative to the test folder; "" is the folder itself
};

class AnimationWriterTest : public ::testing::TestWithParam<FormatCase> {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': one folder, not two.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    m_dir = fs::temp_directory_path() / ("lightlab-writer-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  AnimationSettings settings() const {
    AnimationSettings s;
    s.format = GetParam().format;
    s.output = m_dir / GetParam().output;
    s.width = 64;
    s.height = 48;
    s.fps = 10;
    return s;
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(m_dir))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::unique_ptr<AnimationWriter> open() {
    std::string error;
    auto writer = openAnimationWriter(settings(), &error);
    EXPECT_TRUE(writer) << error;
    return writer;
  }

  fs::path m_dir;
};

TEST_P(AnimationWriterTest, CancelHalfwayLeavesNothing) {
  auto writer = open();
  ASSERT_TRUE(writer);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(writer->addFrame(gradient(64, 48, i), "{}"), std::nullopt);
  }
  EXPECT_EQ(writer->frameCount(), 3);
  writer->cancel();
  EXPECT_EQ(files(), std::vector<std::string>{});
  writer->cancel();  // twice is fine
  EXPECT_NE(writer->finish(), std::nullopt);
  EXPECT_NE(writer->addFrame(gradient(64, 48, 0), "{}"), std::nullopt);
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_P(AnimationWriterTest, DestroyingWithoutFinishIsCancel) {
  {
    auto writer = open();
    ASSERT_TRUE(writer);
    ASSERT_EQ(writer->addFrame(gradient(64, 48, 0), "{}"), std::nullopt);
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_P(AnimationWriterTest, AFrameOfTheWrongSizeFailsAndLeavesNothing) {
  auto writer = open();
  ASSERT_TRUE(writer);
  ASSERT_EQ(writer->addFrame(gradient(64, 48, 0), "{}"), std::nullopt);
  const auto problem = writer->addFrame(gradient(32, 48, 1), "{}");
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("32x48, not 64x48"), std::string::npos) << *problem;
  EXPECT_NE(writer->finish(), std::nullopt);
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_P(AnimationWriterTest, FinishWithNoFrameIsAnErrorAndLeavesNothing) {
  auto writer = open();
  ASSERT_TRUE(writer);
  const auto problem = writer->finish();
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("at least one frame"), std::string::npos) << *problem;
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_P(AnimationWriterTest, FinishLeavesExactlyTheOutput) {
  auto writer = open();
  ASSERT_TRUE(writer);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(writer->addFrame(gradient(64, 48, i), "{}"), std::nullopt);
  }
  ASSERT_EQ(writer->finish(), std::nullopt);
  if (GetParam().format == AnimationFormat::PngFolder) {
    EXPECT_EQ(files(),
              (std::vector<std::string>{"frame-0000.png", "frame-0001.png", "frame-0002.png", "frame-0003.png"}));
  } else {
    EXPECT_EQ(files(), std::vector<std::string>{GetParam().output});
    const test::DecodedVideo v = test::decodeVideo(m_dir / GetParam().output);
    EXPECT_EQ(v.error, "");
    EXPECT_EQ(v.frames.size(), 4u);
    // Readable by everyone the umask allows, as every file LightLab writes.
    const auto perms = fs::status(m_dir / GetParam().output).permissions();
    EXPECT_NE(perms & fs::perms::others_read, fs::perms::none);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, AnimationWriterTest,
                         ::testing::Values(FormatCase{"mp4", AnimationFormat::Mp4, "a.mp4"},
                                           FormatCase{"webm", AnimationFormat::WebM, "a.webm"},
                                           FormatCase{"gif", AnimationFormat::Gif, "a.gif"},
                                           FormatCase{"png", AnimationFormat::PngFolder, ""}),
                         [](const ::testing::TestParamInfo<FormatCase>& param) {
                           return std::string(param.param.name);
                         });

TEST(AnimationFormat, TheOutputsNameChoosesIt) {
  EXPECT_EQ(animationFormatFor("a.mp4"), AnimationFormat::Mp4);
  EXPECT_EQ(animationFormatFor("a.MP4"), AnimationFormat::Mp4);
  EXPECT_EQ(animationFormatFor("x/a.webm"), AnimationFormat::WebM);
  EXPECT_EQ(animationFormatFor("a.gif"), AnimationFormat::Gif);
  EXPECT_EQ(animationFormatFor("frames/"), AnimationFormat::PngFolder);
  EXPECT_EQ(animationFormatFor("a.avi"), std::nullopt);
  EXPECT_EQ(animationFormatFor("a.png"), std::nullopt);
}

TEST(AnimationSettingsCheck, OddSizesAreRefusedForH264Only) {
  const fs::path dir = fs::temp_directory_path() / ("lightlab-odd-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string error;
  AnimationSettings s{dir / "a.mp4", AnimationFormat::Mp4, 63, 48, 10};
  EXPECT_EQ(openAnimationWriter(s, &error), nullptr);
  EXPECT_NE(error.find("use 62x48 or 64x48"), std::string::npos) << error;
  s.output = dir / "a.webm";
  s.format = AnimationFormat::WebM;
  auto webm = openAnimationWriter(s, &error);
  EXPECT_NE(webm, nullptr) << error;
  webm.reset();
  s.fps = 0;
  EXPECT_EQ(openAnimationWriter(s, &error), nullptr);
  EXPECT_NE(error.find("frames per second"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightlab

// gl::Framebuffer: both colour storages hold what was drawn, and only bind()
// changes what is bound (the binding rule in gl/framebuffer.hpp).

#include "gl/framebuffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <vector>

namespace lightlab::gl {
namespace {

constexpr int kWidth = 24;
constexpr int kHeight = 16;

GLuint bound(GLenum binding) {
  GLint name = 0;
  glGetIntegerv(binding, &name);
  return static_cast<GLuint>(name);
}

const char* nameOf(ColourStorage storage) {
  return storage == ColourStorage::Texture ? "Texture" : "Renderbuffer";
}

}  // namespace

void PrintTo(ColourStorage storage, std::ostream* os) {
  *os << nameOf(storage);
}

namespace {

class FramebufferTest : public ::testing::TestWithParam<ColourStorage> {
 protected:
  void TearDown() override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
  }
};

TEST_P(FramebufferTest, ReadsBackWhatWasDrawn) {
  Framebuffer target(kWidth, kHeight, GetParam());
  ASSERT_TRUE(target.valid());
  EXPECT_EQ(target.texture() != 0, GetParam() == ColourStorage::Texture);
  target.bind();
  glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // A lower-left quarter in red shows the rows come back top row first.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, kWidth / 2, kHeight / 2);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const std::vector<std::uint8_t> pixels = target.readRgba();
  ASSERT_EQ(pixels.size(), static_cast<std::size_t>(kWidth * kHeight * 4));
  const std::vector<std::uint8_t> topLeft(pixels.begin(), pixels.begin() + 4);
  const std::size_t bottomLeftAt = static_cast<std::size_t>((kHeight - 1) * kWidth) * 4;
  const std::vector<std::uint8_t> bottomLeft(pixels.begin() + static_cast<std::ptrdiff_t>(bottomLeftAt),
                                             pixels.begin() + static_cast<std::ptrdiff_t>(bottomLeftAt + 4));
  EXPECT_EQ(topLeft, (std::vector<std::uint8_t>{0, 128, 255, 255}));
  EXPECT_EQ(bottomLeft, (std::vector<std::uint8_t>{255, 0, 0, 255}));
}

TEST_P(FramebufferTest, CreatingOneKeepsWhatIsBound) {
  Framebuffer outer(kWidth, kHeight);
  ASSERT_TRUE(outer.valid());
  outer.bind();
  const GLuint outerName = bound(GL_DRAW_FRAMEBUFFER_BINDING);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  GLuint renderbuffer = 0;
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);

  const Framebuffer inner(kWidth, kHeight, GetParam());
  ASSERT_TRUE(inner.valid());
  EXPECT_EQ(bound(GL_DRAW_FRAMEBUFFER_BINDING), outerName);
  EXPECT_EQ(bound(GL_READ_FRAMEBUFFER_BINDING), outerName);
  EXPECT_EQ(bound(GL_TEXTURE_BINDING_2D), texture);
  EXPECT_EQ(bound(GL_RENDERBUFFER_BINDING), renderbuffer);
  glDeleteTextures(1, &texture);
  glDeleteRenderbuffers(1, &renderbuffer);
}

TEST_P(FramebufferTest, ReadingBackKeepsWhatIsBound) {
  Framebuffer outer(kWidth, kHeight);
  const Framebuffer inner(kWidth, kHeight, GetParam());
  ASSERT_TRUE(outer.valid() && inner.valid());
  outer.bind();
  const GLuint outerName = bound(GL_READ_FRAMEBUFFER_BINDING);
  (void)inner.readRgba();
  EXPECT_EQ(bound(GL_READ_FRAMEBUFFER_BINDING), outerName);
  EXPECT_EQ(bound(GL_DRAW_FRAMEBUFFER_BINDING), outerName);
}

TEST_P(FramebufferTest, TooLargeIsInvalidAndLeavesNoGlError) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  const Framebuffer target(maxSize + 1, 1, GetParam());
  EXPECT_FALSE(target.valid());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Storage, FramebufferTest,
                         ::testing::Values(ColourStorage::Renderbuffer, ColourStorage::Texture),
                         [](const ::testing::TestParamInfo<ColourStorage>& param) { return nameOf(param.param); });

}  // namespace
}  // namespace lightlab::gl

#include "gl_test_environment.hpp"

#include "gl/debug_output.hpp"

#include <iostream>

namespace lightlab::testing {

void GlTestEnvironment::SetUp() {
  std::string error;
  m_context = HeadlessContext::create(&error);
  ASSERT_TRUE(m_context) << error;
  std::cerr << "[ GL       ] " << m_context->description() << "\n";
  m_renderer = SceneRenderer::create(ShaderFileSource(), &error);
  ASSERT_TRUE(m_renderer) << error;
  gl::enableDebugOutput([](bool isError, const std::string& message) {
    if (isError) {
      ADD_FAILURE() << "GL debug output: " << message;
    }
  });
}

int glDebugErrors() {
  return gl::debugErrorCount();
}

namespace {
GlTestEnvironment* g_environment = nullptr;  // owned by GoogleTest
}  // namespace

SceneRenderer* sharedRenderer() {
  return g_environment ? g_environment->renderer() : nullptr;
}

}  // namespace lightlab::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  lightlab::testing::g_environment = new lightlab::testing::GlTestEnvironment();
  ::testing::AddGlobalTestEnvironment(lightlab::testing::g_environment);
  return RUN_ALL_TESTS();
}

#include "gl_test_environment.hpp"

#include "gl/debug_output.hpp"

#include <iostream>

namespace lightlab::testing {

void GlTestEnvironment::SetUp() {
  std::string error;
  m_context = HeadlessContext::create(&error);
  ASSERT_TRUE(m_context) << error;
  std::cerr << "[ GL       ] " << m_context->description() << "\n";
  gl::enableDebugOutput([](bool isError, const std::string& message) {
    if (isError) {
      ADD_FAILURE() << "GL debug output: " << message;
    }
  });
}

int glDebugErrors() {
  return gl::debugErrorCount();
}

}  // namespace lightlab::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new lightlab::testing::GlTestEnvironment());
  return RUN_ALL_TESTS();
}

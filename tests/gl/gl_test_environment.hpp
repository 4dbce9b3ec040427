#pragma once

// One EGL surfaceless context for a whole GL test binary, made current
// before any test runs. The GL tier runs in CI: llvmpipe needs no GPU and
// no display.

#include "headless/egl_context.hpp"
#include "render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace lightlab::testing {

class GlTestEnvironment : public ::testing::Environment {
 public:
  void SetUp() override;
  // GL objects must die before their context: the shared renderer goes first.
  void TearDown() override {
    m_renderer.reset();
    m_context.reset();
  }

  SceneRenderer* renderer() const { return m_renderer.get(); }

 private:
  std::unique_ptr<HeadlessContext> m_context;
  std::unique_ptr<SceneRenderer> m_renderer;
};

/// The renderer with the shipped shaders, shared by the tests of a binary.
SceneRenderer* sharedRenderer();

/// Errors or high-severity messages KHR_debug reported so far.
int glDebugErrors();

}  // namespace lightlab::testing

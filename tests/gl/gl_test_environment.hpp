#pragma once

// One EGL surfaceless context for a whole GL test binary, made current
// before any test runs. The GL tier runs in CI: llvmpipe needs no GPU and
// no display.

#include "headless/egl_context.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace lightlab::testing {

class GlTestEnvironment : public ::testing::Environment {
 public:
  void SetUp() override;
  void TearDown() override { m_context.reset(); }

 private:
  std::unique_ptr<HeadlessContext> m_context;
};

/// Errors or high-severity messages KHR_debug reported so far.
int glDebugErrors();

}  // namespace lightlab::testing

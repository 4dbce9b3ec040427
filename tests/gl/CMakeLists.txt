# GL tier: renders headless through EGL (llvmpipe in CI) and compares with core.
add_executable(lightlab_gl_tests
  agreement_test.cpp
  framebuffer_test.cpp
  teach_tools_test.cpp
  view_labels_test.cpp
  cpu_reference.cpp
  gl_test_environment.cpp
)
target_link_libraries(lightlab_gl_tests PRIVATE lightlab_app_lib GTest::gtest lightlab_warnings)
gtest_discover_tests(lightlab_gl_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS gl ENVIRONMENT "EGL_PLATFORM=surfaceless")

# app/export: the WebGL page `lightlab export-webgl` writes, as text (no GL;
# tests/web/export_webgl_test.mjs draws it in Chromium). glslangValidator
# (Debian's glslang-tools, scripts/install-deps.sh) compiles every variant's
# shaders as GLSL ES 1.00 with Appendix A's limits, as WebGL 1 enforces them.
find_program(LIGHTLAB_GLSLANG_VALIDATOR glslangValidator)
add_executable(lightlab_export_tests page_template_test.cpp webgl_page_test.cpp)
target_link_libraries(lightlab_export_tests PRIVATE lightlab_app_lib GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_export_tests PRIVATE
  LIGHTLAB_GLSLANG_VALIDATOR="${LIGHTLAB_GLSLANG_VALIDATOR}"
  LIGHTLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(lightlab_export_tests PROPERTIES LABELS export)

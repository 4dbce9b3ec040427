# glTF loading: pure CPU tests (no GL), and headless renders of the samples.
add_executable(lightlab_assets_tests
  gltf_hostile_test.cpp
  gltf_invalid_test.cpp
  gltf_samples_test.cpp
  gltf_units_test.cpp
  gltf_test_support.cpp
  mesh_simplification_test.cpp
)
target_link_libraries(lightlab_assets_tests PRIVATE
  LightLab::Assets nlohmann_json::nlohmann_json GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_assets_tests PRIVATE
  LIGHTLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(lightlab_assets_tests PROPERTIES LABELS assets)

# Renders each sample through `lightlab render`'s code path (EGL surfaceless).
add_executable(lightlab_assets_render_tests
  gltf_render_test.cpp
  gltf_test_support.cpp
)
target_link_libraries(lightlab_assets_render_tests PRIVATE
  lightlab_app_lib nlohmann_json::nlohmann_json GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_assets_render_tests PRIVATE
  LIGHTLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(lightlab_assets_render_tests PROPERTIES LABELS "assets;gl")

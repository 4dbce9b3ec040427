add_executable(lightlab_core_tests
  animation_test.cpp
  camera_test.cpp
  challenge_test.cpp
  exponent_match_test.cpp
  formatted_test.cpp
  image_comparison_test.cpp
  lesson_test.cpp
  mesh_test.cpp
  orbit_test.cpp
  parameters_test.cpp
  raycast_test.cpp
  shading_test.cpp
  student_loop_bounds_test.cpp
  text_translations_test.cpp
  transform_test.cpp
  translation_test.cpp
  scene_description_test.cpp
  scene_json_test.cpp
  scene_link_test.cpp
  test_support.hpp
)
target_link_libraries(lightlab_core_tests PRIVATE LightLab::Core GTest::gtest_main lightlab_warnings)
gtest_discover_tests(lightlab_core_tests PROPERTIES LABELS core)

# core/ must stay free of GL, GLFW, EGL and ImGui (docs/architecture.md).
add_test(NAME core.IncludesNoGraphicsHeaders
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${PROJECT_SOURCE_DIR}/cmake/CheckCorePurity.cmake)
set_tests_properties(core.IncludesNoGraphicsHeaders PROPERTIES LABELS core)

# The CPU reference (core only, no GL): shared with the browser tests' tool
# (tests/web/cpu_reference_render.cpp).
add_library(lightlab_cpu_reference STATIC cpu_reference.cpp)
target_include_directories(lightlab_cpu_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_cpu_reference PUBLIC LightLab::Core PRIVATE lightlab_warnings)

# GL tier: renders headless through EGL (llvmpipe in CI) and compares with core.
add_executable(lightlab_gl_tests
  agreement_test.cpp
  challenge_test.cpp
  framebuffer_test.cpp
  specialised_program_test.cpp
  teach_tools_test.cpp
  view_labels_test.cpp
  gl_test_environment.cpp
)
target_link_libraries(lightlab_gl_tests PRIVATE lightlab_cpu_reference lightlab_app_lib GTest::gtest lightlab_warnings)
gtest_discover_tests(lightlab_gl_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS gl ENVIRONMENT "EGL_PLATFORM=surfaceless")

# The renderer's hot path: a repeated draw allocates nothing. Its own binary,
# because it replaces the global operator new with a counting one.
add_executable(lightlab_hot_path_tests hot_path_test.cpp allocation_counter.cpp gl_test_environment.cpp)
# The replaced operator new and delete stay a file of their own: in one
# source with the tests GCC inlines them into GoogleTest's and warns
# (-Wmismatched-new-delete) on a free() it cannot see is theirs.
set_source_files_properties(allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_definitions(lightlab_hot_path_tests PRIVATE LIGHTLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(lightlab_hot_path_tests PRIVATE lightlab_app_lib GTest::gtest lightlab_warnings)
gtest_discover_tests(lightlab_hot_path_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS gl ENVIRONMENT "EGL_PLATFORM=surfaceless")

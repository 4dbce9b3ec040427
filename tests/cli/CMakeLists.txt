# The command line as a user runs it: the real binary, headless.
add_executable(lightlab_cli_tests render_cli_test.cpp bad_scene_table_test.cpp handout_test.cpp
  export_webgl_cli_test.cpp)
target_link_libraries(lightlab_cli_tests PRIVATE lightlab_app_lib GTest::gtest_main PNG::PNG lightlab_warnings)
target_compile_definitions(lightlab_cli_tests PRIVATE LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>"
  LIGHTLAB_PO_DIR="${PROJECT_SOURCE_DIR}/po")
target_include_directories(lightlab_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(lightlab_cli_tests lightlab)
gtest_discover_tests(lightlab_cli_tests PROPERTIES LABELS cli)

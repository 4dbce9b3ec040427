# app/viewer and app/ui parts that need no window or GL: the lesson player,
# the command table and the animation export's choices.
add_executable(lightlab_viewer_tests exercise_editor_test.cpp exercise_session_test.cpp
  lesson_player_test.cpp commands_test.cpp animation_export_test.cpp
  detail_choice_test.cpp mesh_library_detail_test.cpp drawn_view_test.cpp accessible_controls_test.cpp
  view_description_test.cpp crash_report_test.cpp theme_test.cpp light_nudge_test.cpp webgl_export_test.cpp
  layout_check_test.cpp)
target_link_libraries(lightlab_viewer_tests PRIVATE lightlab_viewer_lib GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_viewer_tests PRIVATE LIGHTLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(lightlab_viewer_tests PROPERTIES LABELS viewer)

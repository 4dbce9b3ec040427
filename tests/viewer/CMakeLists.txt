# app/viewer and app/ui parts that need no window or GL: the lesson player
# and the command table.
add_executable(lightlab_viewer_tests lesson_player_test.cpp commands_test.cpp)
target_link_libraries(lightlab_viewer_tests PRIVATE lightlab_viewer_lib GTest::gtest_main lightlab_warnings)
gtest_discover_tests(lightlab_viewer_tests PROPERTIES LABELS viewer)

# Animated exports (issue 12): the writers as the viewer drives them, and
# `lightlab render --animate/--orbit` as a user runs it, the files decoded
# with libavformat/libavcodec.
add_executable(lightlab_video_tests animation_cli_test.cpp animation_writer_test.cpp decoded_video.cpp)
target_link_libraries(lightlab_video_tests PRIVATE lightlab_video lightlab_image LightLab::Core PkgConfig::LIBAV
  GTest::gtest_main lightlab_warnings)
target_compile_definitions(lightlab_video_tests PRIVATE LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>")
target_include_directories(lightlab_video_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(lightlab_video_tests lightlab)
gtest_discover_tests(lightlab_video_tests PROPERTIES LABELS video)

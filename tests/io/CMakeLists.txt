# app/io: the file writing every other part of LightLab goes through.
add_executable(lightlab_io_tests atomic_file_test.cpp)
target_link_libraries(lightlab_io_tests PRIVATE lightlab_app_lib GTest::gtest_main lightlab_warnings)
gtest_discover_tests(lightlab_io_tests PROPERTIES LABELS io)

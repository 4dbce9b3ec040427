# The browser tests' desktop helper (tests/web/run_web_tests.sh runs the page
# in Chromium): core's CPU reference of a scene file and its interior mask.
add_executable(lightlab_cpu_reference_render cpu_reference_render.cpp)
target_link_libraries(lightlab_cpu_reference_render PRIVATE lightlab_cpu_reference lightlab_app_lib lightlab_warnings)

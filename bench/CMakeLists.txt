# Benchmarks: run them all with `bash bench/run.sh` (bench/README.md lists them).
find_package(benchmark REQUIRED)

add_executable(lightlab_core_bench core_shading_bench.cpp)
target_link_libraries(lightlab_core_bench PRIVATE LightLab::Core benchmark::benchmark lightlab_warnings)

if(LIGHTLAB_BUILD_APP)
  add_executable(lightlab_frame_time_bench frame_time_bench.cpp)
  target_link_libraries(lightlab_frame_time_bench PRIVATE lightlab_app_lib lightlab_warnings)

  add_executable(lightlab_load_time_bench load_time_bench.cpp)
  target_link_libraries(lightlab_load_time_bench PRIVATE lightlab_app_lib lightlab_warnings)
  target_compile_definitions(lightlab_load_time_bench PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The floor for `lightlab render` latency: raw EGL + GL + libpng drawing the
  # same cube with the same shader files into the same PNG, nothing else.
  add_executable(lightlab_minimal_render minimal_render.cpp)
  target_link_libraries(lightlab_minimal_render PRIVATE lightlab_app_lib PkgConfig::EGL lightlab_warnings)
endif()

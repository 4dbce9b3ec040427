# Smoke test of third_party/web on its own: one program, built with emcmake
# against the web targets under their desktop names and run under node by
# tests/web/third_party_smoke.sh. CXX only, as the app's project() is, to
# prove third_party/web brings its C support along.
cmake_minimum_required(VERSION 3.25)
project(LightLabWebThirdPartySmoke LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

add_subdirectory(../../../third_party/web third_party_web)

add_executable(lightlab_web_smoke smoke.cpp)
target_compile_options(lightlab_web_smoke PRIVATE -Wall -Wextra -Werror)
target_link_libraries(lightlab_web_smoke PRIVATE
  PNG::PNG ZLIB::ZLIB LightLab::ImGui PkgConfig::STB TinyGLTF::TinyGLTF
  glm::glm nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(lightlab_web_smoke PRIVATE CLI11::CLI11)
  target_compile_definitions(lightlab_web_smoke PRIVATE SMOKE_HAVE_CLI11)
endif()
# Node, not a browser: no WebGL, so the program references the GL backends
# without calling them. MEMFS (the default file system) holds the PNG.
target_link_options(lightlab_web_smoke PRIVATE -sENVIRONMENT=node -sEXIT_RUNTIME=1)

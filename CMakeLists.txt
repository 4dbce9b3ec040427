# 3.25 for everything but the grader alone (LIGHTLAB_GRADER_ONLY without
# tests), which keeps to CMake 3.22: Ubuntu 22.04's, the base image of
# Gradescope's autograders (scripts/package-autograder.sh). The policies are
# those of 3.25 wherever 3.25 runs.
cmake_minimum_required(VERSION 3.22...3.25)
project(LightLab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LIGHTLAB_BUILD_APP "Build the viewer and the headless renderer (needs GL, GLFW, ImGui)" ON)
option(LIGHTLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LIGHTLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(LIGHTLAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Each test target compiled as a few unity sources (CMake's UNITY_BUILD,
# 8 files each): GoogleTest's and nlohmann::json's templates are then
# compiled once a batch instead of once a file (tests/CMakeLists.txt).
option(LIGHTLAB_UNITY_TESTS "Build each test target from unity sources" ON)
option(LIGHTLAB_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(LIGHTLAB_GRADER_ONLY
  "Build only `lightlab grade`: core, the headless renderer and EGL; no GLFW, ImGui, FFmpeg, labels or viewer (what the autograders install)"
  OFF)

if(LIGHTLAB_GRADER_ONLY)
  if(NOT LIGHTLAB_BUILD_APP)
    message(FATAL_ERROR "LIGHTLAB_GRADER_ONLY builds the grader, which is part of the app: leave LIGHTLAB_BUILD_APP on")
  endif()
  if(LIGHTLAB_BUILD_BENCHMARKS OR LIGHTLAB_BUILD_FUZZERS OR EMSCRIPTEN)
    message(FATAL_ERROR "LIGHTLAB_GRADER_ONLY builds `lightlab grade` alone: turn off LIGHTLAB_BUILD_BENCHMARKS and "
                        "LIGHTLAB_BUILD_FUZZERS (they link the whole app), and it has no browser build")
  endif()
endif()
if(CMAKE_VERSION VERSION_LESS 3.25 AND NOT (LIGHTLAB_GRADER_ONLY AND NOT LIGHTLAB_BUILD_TESTS))
  message(FATAL_ERROR "CMake ${CMAKE_VERSION}: LightLab needs 3.25 (Debian 12's). Only the grader alone builds with "
                      "3.22: -DLIGHTLAB_GRADER_ONLY=ON -DLIGHTLAB_BUILD_TESTS=OFF")
endif()

# Rebuilds (CI's several configurations, a developer's fresh build trees)
# reuse earlier compilations when ccache is installed.
find_program(LIGHTLAB_CCACHE ccache)
if(LIGHTLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${LIGHTLAB_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# bin/, share/applications/, share/man/, ... as a distribution expects them.
include(GNUInstallDirs)

# Warnings live in an INTERFACE target that every project target links,
# so third-party headers keep their own flags and nothing is directory-wide.
add_library(lightlab_warnings INTERFACE)
target_compile_options(lightlab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # GCC 12 reports -Wrestrict false positives inside std::string at -O3 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${LIGHTLAB_WARNINGS_AS_ERRORS}>:-Werror>)

if(EMSCRIPTEN)
  # The browser build (scripts/build-web.sh): the viewer only, its libraries
  # compiled from Debian's sources. Exceptions are on everywhere: a hostile
  # file's parse error must reach the error message, not abort the page, and
  # -fexceptions is an ABI choice every object must share.
  enable_language(C)
  set(LIGHTLAB_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  add_subdirectory(third_party/web)
else()
  add_subdirectory(third_party)
endif()
# The shipped translations (po/CODE.po, issue 24): core embeds them, the web
# page's early words are read from them (app/web/web.cmake). English needs
# none; scripts/update-translations.sh merges the template into each.
set(LIGHTLAB_CATALOGS es de zh_CN)
add_subdirectory(core)
if(LIGHTLAB_BUILD_APP)
  add_subdirectory(app)
  if(NOT EMSCRIPTEN AND NOT LIGHTLAB_GRADER_ONLY)
    # Desktop entry, icon, MIME type, man page, and CPack's .deb.
    add_subdirectory(packaging)
  endif()
endif()

if(LIGHTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LIGHTLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(LIGHTLAB_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

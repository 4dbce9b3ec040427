find_package(GTest REQUIRED)
include(GoogleTest)
# The tests' own code at -O1 with line tables: compiling it (GoogleTest's
# macros, nlohmann::json's templates) was over half of every build's time,
# and -O1 -g1 compiles it in about 60 % of -O2 -g's time on CI's 2 cores
# (tests/exercises/grade_formats_test.cpp: 30 s against 18.6 s). What the
# tests exercise (core, app/) keeps the build type's flags.
add_compile_options("$<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:RelWithDebInfo,Release>>:-O1;-g1>")
# Unity sources (LIGHTLAB_UNITY_TESTS): three core test files compiled in
# 75 s one by one and in 28 s as one source. A file whose helpers have the
# names of another's in the same target puts them in a namespace named
# after it (tests/core/scene_json_test.cpp: lightlab::scene_json_tests).
# Lint turns it off, to check each file as itself.
set(CMAKE_UNITY_BUILD ${LIGHTLAB_UNITY_TESTS})
add_subdirectory(core)
add_subdirectory(docs)
add_subdirectory(translations)
if(LIGHTLAB_GRADER_ONLY)
  # The grader alone: its autograders (the tests of the rest link the viewer's layers).
  add_subdirectory(autograder)
elseif(LIGHTLAB_BUILD_APP)
  add_subdirectory(autograder)
  add_subdirectory(assets)
  add_subdirectory(gl)
  add_subdirectory(io)
  add_subdirectory(cli)
  add_subdirectory(exercises)
  add_subdirectory(export)
  add_subdirectory(viewer)
  add_subdirectory(video)
  add_subdirectory(e2e)
  add_subdirectory(soak)
  add_subdirectory(web)
endif()

# app/'s layers point one way (docs/architecture.md): a file that includes
# against the direction, or a GL, GLFW, EGL or Emscripten header outside its
# one layer, fails this.
add_test(NAME app.IncludesFollowTheLayers
  COMMAND ${CMAKE_COMMAND} -DAPP_DIR=${PROJECT_SOURCE_DIR}/app -P ${PROJECT_SOURCE_DIR}/cmake/CheckAppLayers.cmake)
set_tests_properties(app.IncludesFollowTheLayers PROPERTIES LABELS core)

# The lighting core: pure C++20 over GLM. No GL, GLFW, EGL or ImGui here;
# cmake/CheckCorePurity.cmake (CTest core.IncludesNoGraphicsHeaders, in
# tests/core/CMakeLists.txt) enforces that in CI.
# The translations (po/*.po, issue 24), embedded at build time so that the
# desktop, the headless renderer and the web page read the same catalogs
# with no file to find at run time: LIGHTLAB_CATALOGS (the top level's list).
set(catalog_args "")
set(catalog_paths "")
foreach(code IN LISTS LIGHTLAB_CATALOGS)
  list(APPEND catalog_args "${code}.po=${PROJECT_SOURCE_DIR}/po/${code}.po")
  list(APPEND catalog_paths "${PROJECT_SOURCE_DIR}/po/${code}.po")
endforeach()
string(REPLACE ";" "\\;" catalog_list "${catalog_args}")
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/shipped_catalogs.cpp"
  COMMAND ${CMAKE_COMMAND} "-DFILES=${catalog_list}" "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shipped_catalogs.cpp"
    -DNAMESPACE=lightlab::i18n -DFUNCTION=shippedCatalogFiles -DHEADER=lightlab/translation.hpp
    -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
  DEPENDS ${catalog_paths} "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
  COMMENT "Embedding po/")

add_library(lightlab_core STATIC
  src/animation.cpp
  src/builtin_challenges.cpp
  src/builtin_exercises.cpp
  src/builtin_lessons.cpp
  src/builtin_scenes.cpp
  src/camera.cpp
  src/challenge.cpp
  src/exercise.cpp
  src/exercise_code.cpp
  src/exponent_match.cpp
  src/grade_csv.cpp
  src/grade_formats.cpp
  src/grade_report.cpp
  src/image_comparison.cpp
  src/lesson.cpp
  src/light.cpp
  src/mesh.cpp
  src/parameters.cpp
  src/raycast.cpp
  src/scene.cpp
  src/scene_description.cpp
  src/scene_json.cpp
  src/scene_link.cpp
  src/number_text.cpp
  src/orbit.cpp
  src/shading.cpp
  src/student_code_tokens.cpp
  src/student_loop_bounds.cpp
  src/text_translations.cpp
  src/transform.cpp
  src/translation.cpp
  src/shipped_languages.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/shipped_catalogs.cpp"
)
add_library(LightLab::Core ALIAS lightlab_core)
target_include_directories(lightlab_core PUBLIC include)
target_compile_definitions(lightlab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(lightlab_core
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json lightlab_warnings)

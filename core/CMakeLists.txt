# The lighting core: pure C++20 over GLM. No GL, GLFW, EGL or ImGui here;
# cmake/CheckCorePurity.cmake (CTest core.IncludesNoGraphicsHeaders, in
# tests/core/CMakeLists.txt) enforces that in CI.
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
  src/transform.cpp
  src/translation.cpp
)
add_library(LightLab::Core ALIAS lightlab_core)
target_include_directories(lightlab_core PUBLIC include)
target_compile_definitions(lightlab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(lightlab_core
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json lightlab_warnings)

# Shaders: embedded at build time (a step that depends on each file), and read
# from the source tree instead when LIGHTLAB_SHADERS_FROM_SOURCE is on (hot reload).
option(LIGHTLAB_SHADERS_FROM_SOURCE "Read shaders from the source tree at run time (development)" OFF)
set(LIGHTLAB_SHADER_FILES lighting.glsl phong.vert phong.frag flat_color.vert flat_color.frag
  passthrough.vert passthrough.frag heat_map.glsl fullscreen.vert difference.frag
  webgl_export/page.html webgl_export/lit.vert webgl_export/lit.frag webgl_export/lighting.glsl
  webgl_export/check.js)
set(embed_args "")
set(shader_paths "")
foreach(f IN LISTS LIGHTLAB_SHADER_FILES)
  list(APPEND embed_args "${f}=${PROJECT_SOURCE_DIR}/shaders/${f}")
  list(APPEND shader_paths "${PROJECT_SOURCE_DIR}/shaders/${f}")
endforeach()
string(REPLACE ";" "\\;" embed_list "${embed_args}")
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
add_custom_command(
  OUTPUT "${embedded_cpp}"
  COMMAND ${CMAKE_COMMAND} "-DFILES=${embed_list}" "-DOUTPUT=${embedded_cpp}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
  DEPENDS ${shader_paths} "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
  COMMENT "Embedding shaders/")

add_subdirectory(assets)

# One target per layer, the dependencies pointing one way (docs/
# architecture.md draws them; CTest app.IncludesFollowTheLayers checks every
# include against the same order). The lists are shared with the browser
# build (web/web.cmake), which compiles them all but the desktop-only ones.
set(LIGHTLAB_IO_SOURCES io/atomic_file.cpp)
set(LIGHTLAB_GL_SOURCES
  gl/debug_output.cpp
  gl/driver_heap.cpp
  gl/framebuffer.cpp
  gl/mesh_buffer.cpp
  gl/program.cpp
  gl/shader_stage.cpp
  gl/window_framebuffer.cpp
)
set(LIGHTLAB_IMAGE_SOURCES image/png_file.cpp)
set(LIGHTLAB_RENDER_SOURCES
  render/challenge_images.cpp
  render/comparison_renderer.cpp
  render/exercise_case_grader.cpp
  render/exercise_program.cpp
  render/lighting_variant.cpp
  render/mesh_library.cpp
  render/offscreen_render.cpp
  render/overlay_renderer.cpp
  render/program_cache.cpp
  render/scene_renderer.cpp
  render/shader_constants.cpp
  render/shader_program.cpp
  render/shader_source.cpp
  render/simplified_mesh_builder.cpp
  render/surface_probe.cpp
  render/teach_overlays.cpp
)
set(LIGHTLAB_LABELS_SOURCES labels/label_painter.cpp labels/view_labels.cpp)
set(LIGHTLAB_INPUT_SOURCES scene_input.cpp)
# `lightlab export-webgl`: the scene as one plain WebGL page (no GL calls; the
# templates are shaders/webgl_export/).
set(LIGHTLAB_EXPORT_SOURCES export/export_meshes.cpp export/export_webgl_command.cpp export/page_template.cpp
  export/starter_cases.cpp
  export/webgl_page.cpp)
# Animated exports (MP4, WebM, GIF, PNG frames) through FFmpeg's libraries
# (desktop only: the browser build has no FFmpeg and does not compile these).
set(LIGHTLAB_VIDEO_SOURCES
  video/animation_format.cpp
  video/animation_writer.cpp
  video/av_support.cpp
  video/gif_writer.cpp
  video/png_frames_writer.cpp
  video/video_writer.cpp
)
# `lightlab grade` and the EGL surfaceless context (desktop only): LIGHTLAB_GRADING_SOURCES.
include(${CMAKE_CURRENT_SOURCE_DIR}/grading.cmake)
# `lightlab render` (desktop only), over the grading layer's EGL context.
set(LIGHTLAB_HEADLESS_SOURCES headless/animation_command.cpp headless/handout.cpp headless/render_command.cpp
  headless/still_renderer.cpp)
# window/: the GLFW half both windows share (the desktop's and the
# browser's own sides are in the platform lists below).
set(LIGHTLAB_WINDOW_SOURCES window/input.cpp window/window.cpp)
set(LIGHTLAB_UI_SOURCES
  ui/accessible_controls.cpp
  ui/animation_export_panel.cpp
  ui/chrome.cpp
  ui/commands.cpp
  ui/exercise_panel.cpp
  ui/imgui_layer.cpp
  ui/keyboard_focus.cpp
  ui/language_menu.cpp
  ui/layout_check.cpp
  ui/legible_slider.cpp
  ui/challenge_panel.cpp
  ui/lesson_panel.cpp
  ui/lighting_model.cpp
  ui/material_presets.cpp
  ui/model_file_panel.cpp
  ui/detail_note.cpp
  ui/notices.cpp
  ui/probe_panel.cpp
  ui/presentation.cpp
  ui/scene_panels.cpp
  ui/shininess_explorer.cpp
  ui/show_code_window.cpp
  ui/teach_panels.cpp
  ui/theme.cpp
  ui/translated_label.cpp
  ui/webgl_export_window.cpp
  ui/widgets.cpp
)
set(LIGHTLAB_VIEWER_SOURCES
  viewer/camera_control.cpp
  viewer/exercise_grade_result.cpp
  viewer/exercise_grading_in_page.cpp
  viewer/exercise_live_check.cpp
  viewer/exercise_session.cpp
  viewer/exercise_work.cpp
  viewer/detail_choice.cpp
  viewer/frame_log.cpp
  viewer/lesson_player.cpp
  viewer/challenge_view.cpp
  viewer/lesson_session.cpp
  viewer/lesson_tools.cpp
  viewer/light_nudge.cpp
  viewer/light_picking.cpp
  viewer/model_open.cpp
  viewer/scene_document.cpp
  viewer/drawn_view.cpp
  viewer/scene_view.cpp
  viewer/screenshot_capture.cpp
  viewer/screenshot_files.cpp
  viewer/script.cpp
  viewer/shader_watcher.cpp
  viewer/start_scene.cpp
  viewer/teach_tools.cpp
  viewer/undo_history.cpp
  viewer/view_description.cpp
  viewer/view_navigation.cpp
  viewer/viewer_app.cpp
  viewer/viewer_settings.cpp
  viewer/webgl_export.cpp
)
# The desktop's side of the platform seams: its window, file dialog, loop.
set(LIGHTLAB_DESKTOP_WINDOW_SOURCES window/desktop_window.cpp)
set(LIGHTLAB_DESKTOP_UI_SOURCES ui/file_dialog.cpp ui/font_lookup.cpp)
set(LIGHTLAB_WEB_UI_SOURCES ui/font_lookup_web.cpp)
set(LIGHTLAB_DESKTOP_VIEWER_SOURCES platform/desktop_platform.cpp viewer/animation_export.cpp viewer/exercise_grading.cpp
  viewer/crash_report.cpp viewer/signal_watcher.cpp viewer/run_viewer.cpp)

if(EMSCRIPTEN)
  include(web/web.cmake)
  return()
endif()

function(lightlab_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(lightlab_${name} STATIC ${arg_SOURCES})
  target_include_directories(lightlab_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lightlab_${name} PUBLIC LightLab::Core ${arg_PUBLIC} PRIVATE lightlab_warnings ${arg_PRIVATE})
endfunction()

lightlab_layer(io SOURCES ${LIGHTLAB_IO_SOURCES})
lightlab_layer(gl SOURCES ${LIGHTLAB_GL_SOURCES} PUBLIC PkgConfig::EPOXY)
lightlab_layer(image SOURCES ${LIGHTLAB_IMAGE_SOURCES} PUBLIC lightlab_io PRIVATE PNG::PNG)
find_package(Threads REQUIRED)
lightlab_layer(render SOURCES ${LIGHTLAB_RENDER_SOURCES} "${embedded_cpp}"
  PUBLIC lightlab_gl lightlab_image LightLab::Assets lightlab_io PRIVATE Threads::Threads)
target_include_directories(lightlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
if(LIGHTLAB_SHADERS_FROM_SOURCE)
  target_compile_definitions(lightlab_render PRIVATE LIGHTLAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
endif()
lightlab_layer(grading SOURCES ${LIGHTLAB_GRADING_SOURCES}
  PUBLIC lightlab_render PRIVATE PkgConfig::EGL nlohmann_json::nlohmann_json)

if(LIGHTLAB_GRADER_ONLY)
  # `lightlab grade` alone (the autograders' build): no GLFW, ImGui, FFmpeg,
  # stb_truetype labels or viewer; main.cpp leaves out the viewer and
  # `render` without LIGHTLAB_WITH_VIEWER.
  add_executable(lightlab main.cpp)
  target_link_libraries(lightlab PRIVATE lightlab_grading CLI11::CLI11 lightlab_warnings)
  target_compile_definitions(lightlab PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}")
  install(TARGETS lightlab RUNTIME DESTINATION bin)
  return()
endif()

lightlab_layer(labels SOURCES ${LIGHTLAB_LABELS_SOURCES} PUBLIC lightlab_render lightlab_image PRIVATE PkgConfig::STB)
lightlab_layer(input SOURCES ${LIGHTLAB_INPUT_SOURCES} PUBLIC lightlab_image)
lightlab_layer(export SOURCES ${LIGHTLAB_EXPORT_SOURCES} PUBLIC lightlab_render lightlab_input lightlab_io)
lightlab_layer(video SOURCES ${LIGHTLAB_VIDEO_SOURCES} PUBLIC lightlab_image lightlab_io PRIVATE PkgConfig::LIBAV)
lightlab_layer(headless SOURCES ${LIGHTLAB_HEADLESS_SOURCES}
  PUBLIC lightlab_grading lightlab_render lightlab_labels lightlab_input lightlab_video
  PRIVATE PkgConfig::EGL nlohmann_json::nlohmann_json)
# window/ is the one place that includes GLFW.
lightlab_layer(window SOURCES ${LIGHTLAB_WINDOW_SOURCES} ${LIGHTLAB_DESKTOP_WINDOW_SOURCES}
  PUBLIC LightLab::ImGui glfw)
lightlab_layer(ui SOURCES ${LIGHTLAB_UI_SOURCES} ${LIGHTLAB_DESKTOP_UI_SOURCES}
  PUBLIC lightlab_window lightlab_labels lightlab_render lightlab_io LightLab::ImGui
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::FONTCONFIG)
find_package(Threads REQUIRED)
lightlab_layer(viewer SOURCES ${LIGHTLAB_VIEWER_SOURCES} ${LIGHTLAB_DESKTOP_VIEWER_SOURCES}
  PUBLIC lightlab_ui lightlab_window lightlab_input lightlab_labels lightlab_render lightlab_export
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads lightlab_video lightlab_headless)

# What the tests and tools link: everything below the viewer, and the viewer.
add_library(lightlab_app_lib INTERFACE)
target_link_libraries(lightlab_app_lib INTERFACE lightlab_headless lightlab_grading lightlab_labels lightlab_render
  lightlab_input lightlab_video lightlab_export)
add_library(lightlab_viewer_lib INTERFACE)
target_link_libraries(lightlab_viewer_lib INTERFACE lightlab_viewer lightlab_app_lib)

add_executable(lightlab main.cpp)
target_link_libraries(lightlab PRIVATE lightlab_viewer_lib CLI11::CLI11 lightlab_warnings)
target_compile_definitions(lightlab PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}" LIGHTLAB_WITH_VIEWER)
install(TARGETS lightlab RUNTIME DESTINATION bin)

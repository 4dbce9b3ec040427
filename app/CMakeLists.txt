# Shaders: embedded at build time (a step that depends on each file), and read
# from the source tree instead when LIGHTLAB_SHADERS_FROM_SOURCE is on (hot reload).
option(LIGHTLAB_SHADERS_FROM_SOURCE "Read shaders from the source tree at run time (development)" OFF)
set(LIGHTLAB_SHADER_FILES lighting.glsl phong.vert phong.frag flat_color.vert flat_color.frag
  passthrough.vert passthrough.frag heat_map.glsl fullscreen.vert difference.frag)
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

# The source lists are shared with the browser build (web/), which
# compiles the same files but for the desktop-only ones named apart here.
# The GL wrappers, the renderer, image files: everything both builds draw with.
set(LIGHTLAB_RENDER_SOURCES
  gl/debug_output.cpp
  gl/framebuffer.cpp
  gl/mesh_buffer.cpp
  gl/program.cpp
  gl/window_framebuffer.cpp
  image/label_painter.cpp
  image/png_file.cpp
  io/atomic_file.cpp
  render/comparison_renderer.cpp
  render/mesh_library.cpp
  render/offscreen_render.cpp
  render/overlay_renderer.cpp
  render/scene_renderer.cpp
  render/shader_constants.cpp
  render/shader_source.cpp
  render/surface_probe.cpp
  render/view_labels.cpp
  scene_input.cpp
)
# `lightlab render`: the EGL surfaceless context (desktop only).
set(LIGHTLAB_HEADLESS_SOURCES
  headless/egl_context.cpp
  headless/render_command.cpp
)
# The viewer: ui/ the ImGui panels over a plain core Scene, viewer/ the app
# object that ties them up, window/ the GLFW half both windows share.
set(LIGHTLAB_VIEWER_SOURCES
  ui/chrome.cpp
  ui/commands.cpp
  ui/imgui_layer.cpp
  ui/lighting_model.cpp
  ui/material_presets.cpp
  ui/model_file_panel.cpp
  ui/notices.cpp
  ui/probe_panel.cpp
  ui/presentation.cpp
  ui/scene_panels.cpp
  ui/shininess_explorer.cpp
  ui/teach_panels.cpp
  ui/widgets.cpp
  viewer/camera_control.cpp
  viewer/frame_log.cpp
  viewer/light_picking.cpp
  viewer/model_open.cpp
  viewer/scene_document.cpp
  viewer/screenshot_capture.cpp
  viewer/screenshot_files.cpp
  viewer/script.cpp
  viewer/shader_watcher.cpp
  viewer/teach_tools.cpp
  viewer/undo_history.cpp
  viewer/viewer_app.cpp
  viewer/view_navigation.cpp
  viewer/viewer_settings.cpp
  window/input.cpp
  window/window.cpp
)
# The desktop's side of the platform seams: its window, file dialog, loop.
set(LIGHTLAB_DESKTOP_VIEWER_SOURCES
  ui/file_dialog.cpp
  platform/desktop_platform.cpp
  viewer/signal_watcher.cpp
  viewer/run_viewer.cpp
  window/desktop_window.cpp
)

if(EMSCRIPTEN)
  include(web/web.cmake)
  return()
endif()

# Everything but main(): the GL wrappers, the renderer, headless rendering,
# image files. Tests link this too.
add_library(lightlab_app_lib STATIC ${LIGHTLAB_RENDER_SOURCES} ${LIGHTLAB_HEADLESS_SOURCES} "${embedded_cpp}")
target_include_directories(lightlab_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(lightlab_app_lib
  PUBLIC LightLab::Core LightLab::Assets PkgConfig::EPOXY PkgConfig::EGL PNG::PNG
  PRIVATE PkgConfig::STB lightlab_warnings)
if(LIGHTLAB_SHADERS_FROM_SOURCE)
  target_compile_definitions(lightlab_app_lib PRIVATE LIGHTLAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
endif()

# The viewer: window/ is the one place that includes GLFW.
find_package(Threads REQUIRED)
add_library(lightlab_viewer_lib STATIC ${LIGHTLAB_VIEWER_SOURCES} ${LIGHTLAB_DESKTOP_VIEWER_SOURCES})
target_link_libraries(lightlab_viewer_lib
  PUBLIC lightlab_app_lib LightLab::ImGui glfw
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads lightlab_warnings)

add_executable(lightlab main.cpp)
target_link_libraries(lightlab PRIVATE lightlab_viewer_lib CLI11::CLI11 lightlab_warnings)
target_compile_definitions(lightlab PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}")
install(TARGETS lightlab RUNTIME DESTINATION bin)

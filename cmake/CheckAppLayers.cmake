# cmake -P script: fails if a file under APP_DIR includes against the
# direction of app/'s layers (docs/architecture.md draws them), or includes
# a platform header outside the one layer that may. Run by CTest
# (app.IncludesFollowTheLayers) so the layering is checked in CI, as
# core.IncludesNoGraphicsHeaders checks core/.
#
# Each layer may include its own folder, core's lightlab/ headers, and the
# layers named after it; nothing above it. "input" is app/'s own top-level
# scene_input.* (a scene from a file, a PNG or builtin:ID). "grading" is the
# part of headless/ that `lightlab grade` needs (app/grading.cmake lists its
# sources), which LIGHTLAB_GRADER_ONLY builds without labels, input or video.
cmake_policy(VERSION 3.22...3.25)
set(layers
  "io:"
  "gl:"
  "image:io"
  "assets:"
  "render:gl,image,assets,io"
  "grading:render,image,gl,io,assets"
  "labels:render,image"
  "input:image"
  "video:image,io"
  "export:render,assets,io,input"
  "headless:grading,render,labels,image,gl,io,input,video"
  "window:"
  "ui:window,labels,render,io"
  "platform:ui"
  "viewer:gl,image,io,labels,render,assets,ui,window,platform,input,video,grading,headless,export"
  "web:viewer,window,platform"
  "main:grading,headless,viewer,export")
include("${APP_DIR}/grading.cmake")
set(grading_stems "")
foreach(source IN LISTS LIGHTLAB_GRADING_SOURCES)
  string(REGEX REPLACE "\\.cpp$" "" stem "${source}")
  list(APPEND grading_stems "${stem}")
endforeach()
# Header families only one part of app/ may include: the GL loader only
# gl/ (the one place GL calls start from), GLFW only window/, EGL only
# headless/, Emscripten only the browser's sides of the seams, FFmpeg's
# libav*/libsw* only video/ (the browser build has no FFmpeg).
set(families
  "epoxy/|GLES3/:gl"
  "GLFW/:window"
  "EGL/:headless,grading"
  "libav|libsw:video"
  "emscripten:web,window,platform"
  "imgui|backends/:ui,window,viewer,platform")

# A path relative to app/ (a file, or a header as it is included) -> its layer.
function(layer_of_path rel out)
  string(REGEX REPLACE "\\.(cpp|hpp)$" "" stem "${rel}")
  if(stem IN_LIST grading_stems)
    set(${out} "grading" PARENT_SCOPE)
  elseif(rel MATCHES "^([a-z_]+)/")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  elseif(rel MATCHES "^scene_input\\.")
    set(${out} "input" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

function(layer_of file out)
  file(RELATIVE_PATH rel "${APP_DIR}" "${file}")
  layer_of_path("${rel}" layer)
  if(layer)
    set(${out} "${layer}" PARENT_SCOPE)
  else()
    set(${out} "main" PARENT_SCOPE)
  endif()
endfunction()

file(GLOB_RECURSE sources "${APP_DIR}/*.hpp" "${APP_DIR}/*.cpp")
set(bad "")
foreach(f IN LISTS sources)
  layer_of("${f}" layer)
  set(allowed "")
  foreach(entry IN LISTS layers)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    if(name STREQUAL layer)
      list(LENGTH parts n)
      if(n GREATER 1)
        list(GET parts 1 deps)
        string(REPLACE "," ";" allowed "${deps}")
      endif()
    endif()
  endforeach()
  list(APPEND allowed "${layer}")
  file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" header "${line}")
    if(line MATCHES "\"" AND NOT header MATCHES "^lightlab/")
      # "" for a file beside it (third-party glue such as "number_text.hpp")
      layer_of_path("${header}" target)
      if(target AND NOT target IN_LIST allowed)
        string(APPEND bad "${f}: ${layer}/ includes \"${header}\" (${target}/ is not below ${layer}/)\n")
      endif()
    else()
      foreach(family IN LISTS families)
        string(REPLACE ":" ";" parts "${family}")
        list(GET parts 0 pattern)
        list(GET parts 1 owners)
        string(REPLACE "," ";" owners "${owners}")
        if(header MATCHES "^(${pattern})" AND NOT layer IN_LIST owners)
          string(APPEND bad "${f}: ${layer}/ includes <${header}>, which only ${owners} may\n")
        endif()
      endforeach()
    endif()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "app/ includes against its layers (docs/architecture.md):\n${bad}")
endif()
list(LENGTH sources n)
message(STATUS "app/ follows its layers: ${n} files checked")

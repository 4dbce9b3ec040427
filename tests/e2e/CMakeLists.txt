# End-to-end tests of the viewer window under Xvfb (tier 4: the real binary,
# driven by xdotool). Each starts and stops its own X server; they take turns
# (RESOURCE_LOCK): two at once lost their display now and then in CI, and
# their timing checks want the CPU besides.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/e2e: no python3, the viewer end-to-end test is not registered")
  return()
endif()
add_test(NAME viewer_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(viewer_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME viewer_tools_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_tools_e2e.py --lightlab $<TARGET_FILE:lightlab>
          --shaders ${PROJECT_SOURCE_DIR}/shaders)
set_tests_properties(viewer_tools_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME teach_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/teach_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(teach_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME lesson_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lesson_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(lesson_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME animation_export_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/animation_export_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(animation_export_e2e PROPERTIES
  TIMEOUT 180
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME challenge_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/challenge_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(challenge_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
# A 240 k-triangle model: its simplified copy while the mouse is held in the
# view, and an F12 screenshot taken meanwhile that is the full mesh (issue 13).
add_test(NAME large_model_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/large_model_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(large_model_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME exercise_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exercise_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(exercise_e2e PROPERTIES
  TIMEOUT 300
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
# Issue 23: the panels' text at 4.5:1 and control boundaries at 3:1, measured
# on screenshots of each theme at 1280×720, at 1× and at presentation ×2.
add_test(NAME theme_contrast_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/theme_contrast_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(theme_contrast_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
add_test(NAME keyboard_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/keyboard_e2e.py --lightlab $<TARGET_FILE:lightlab>
          --reference $<TARGET_FILE:lightlab_cpu_reference_render>)
set_tests_properties(keyboard_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
# File ▸ Export as WebGL page… from the menus and Ctrl+E: the page `lightlab
# export-webgl` writes; a missing folder and a mesh over the limit write nothing.
add_test(NAME webgl_export_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/webgl_export_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(webgl_export_e2e PROPERTIES
  TIMEOUT 120
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LIGHTLAB_FAIL_ON_GL_ERRORS=1"
  RESOURCE_LOCK xvfb
  LABELS "e2e")
# Issue 24: in each language and the pseudo-locale, at 1x and in presentation
# mode, no text past its window's edge or its button's frame, no '?' glyph.
add_test(NAME translations_layout_e2e
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/translations_layout_e2e.py --lightlab $<TARGET_FILE:lightlab>)
set_tests_properties(translations_layout_e2e PROPERTIES
  TIMEOUT 300
  SKIP_RETURN_CODE 77
  RESOURCE_LOCK xvfb
  LABELS "e2e;translations")

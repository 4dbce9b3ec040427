# The browser build: the viewer as a static web page, WebAssembly drawing
# with WebGL2. The same sources as the desktop's viewer (app/CMakeLists.txt's
# lists) but the desktop-only ones; the platform seams' browser side
# (platform/web_platform.cpp, window/web_window.cpp) and this entry point
# take their place. Third-party libraries come from third_party/web.
add_library(lightlab_web_app STATIC
  ${LIGHTLAB_IO_SOURCES}
  ${LIGHTLAB_GL_SOURCES}
  ${LIGHTLAB_IMAGE_SOURCES}
  ${LIGHTLAB_RENDER_SOURCES}
  ${LIGHTLAB_LABELS_SOURCES}
  ${LIGHTLAB_INPUT_SOURCES}
  ${LIGHTLAB_EXPORT_SOURCES}
  ${LIGHTLAB_WINDOW_SOURCES}
  ${LIGHTLAB_UI_SOURCES}
  ${LIGHTLAB_WEB_UI_SOURCES}
  ${LIGHTLAB_VIEWER_SOURCES}
  platform/web_platform.cpp
  window/web_window.cpp)
target_include_directories(lightlab_web_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(lightlab_web_app
  PUBLIC LightLab::Core LightLab::Assets LightLab::ImGui PNG::PNG LightLab::WebExceptions
  PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json lightlab_warnings)

# Emscripten's GLFW is a JavaScript library; WebGL2 only (the shaders are
# GLSL ES 3.00). The font is DejaVu Sans at the path the desktop reads it
# from, so the ImGui layer and the label painter find it unchanged.
set(LIGHTLAB_WEB_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
if(NOT EXISTS "${LIGHTLAB_WEB_FONT}")
  message(FATAL_ERROR "${LIGHTLAB_WEB_FONT} is missing: apt-get install fonts-dejavu-core")
endif()
# Chinese glyphs: Noto Sans CJK SC (Debian's fonts-noto-cjk, face 2 of the
# collection) cut down by pyftsubset (Debian's fonttools) to the characters
# po/zh_CN.po's translations use (scripts/subset-cjk-font.py): remade when
# the catalog changes, so a new message's characters are in the next build.
# About 190 bytes a character (the collection is 19 MB). The page's
# ui/font_lookup_web.cpp hands it to the ImGui layer, which merges it into
# the atlas as the desktop merges the font fontconfig finds.
set(LIGHTLAB_WEB_CJK_COLLECTION /usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc)
set(LIGHTLAB_WEB_CJK_FACE 2)  # Noto Sans CJK SC (fc-query lists JP, KR, SC, TC, HK)
set(LIGHTLAB_WEB_CJK_PAGE_PATH /usr/share/lightlab/fonts/NotoSansCJKsc-LightLab.otf)  # in the page's files
if(NOT EXISTS "${LIGHTLAB_WEB_CJK_COLLECTION}")
  message(FATAL_ERROR "${LIGHTLAB_WEB_CJK_COLLECTION} is missing: bash scripts/install-web-deps.sh (fonts-noto-cjk)")
endif()
find_program(LIGHTLAB_PYFTSUBSET pyftsubset)
if(NOT LIGHTLAB_PYFTSUBSET)
  message(FATAL_ERROR "pyftsubset is missing: bash scripts/install-web-deps.sh (fonttools)")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(cjk_font "${CMAKE_CURRENT_BINARY_DIR}/NotoSansCJKsc-LightLab.otf")
set(cjk_catalogs "${PROJECT_SOURCE_DIR}/po/zh_CN.po")
add_custom_command(
  OUTPUT "${cjk_font}"
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/subset-cjk-font.py"
          --pyftsubset "${LIGHTLAB_PYFTSUBSET}" --font "${LIGHTLAB_WEB_CJK_COLLECTION}"
          --face ${LIGHTLAB_WEB_CJK_FACE} --output "${cjk_font}" ${cjk_catalogs}
  DEPENDS ${cjk_catalogs} "${PROJECT_SOURCE_DIR}/scripts/subset-cjk-font.py" "${PROJECT_SOURCE_DIR}/scripts/po_catalog.py"
    "${LIGHTLAB_WEB_CJK_COLLECTION}"
  COMMENT "Cutting Noto Sans CJK SC down to the characters of ${cjk_catalogs}")
set_property(SOURCE ui/font_lookup_web.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             "LIGHTLAB_WEB_CJK_FONT=\"${LIGHTLAB_WEB_CJK_PAGE_PATH}\"")

# The page's own words (web/page.js) from the catalogs, for the moment
# before the program runs and can translate them ("Loading LightLab…"):
# a table the page's script starts with (scripts/page-words.py).
# The shipped catalogs only (a .po not shipped would name a language the program does not speak).
list(TRANSFORM LIGHTLAB_CATALOGS PREPEND "${PROJECT_SOURCE_DIR}/po/" OUTPUT_VARIABLE page_catalogs)
list(TRANSFORM page_catalogs APPEND ".po")
set(page_words "${CMAKE_CURRENT_BINARY_DIR}/page_words.js")
add_custom_command(
  OUTPUT "${page_words}"
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/page-words.py" --output "${page_words}" ${page_catalogs}
  DEPENDS ${page_catalogs} "${PROJECT_SOURCE_DIR}/scripts/page-words.py" "${PROJECT_SOURCE_DIR}/scripts/po_catalog.py"
  COMMENT "The page's own words from the catalogs")
add_custom_target(lightlab_web_page_files DEPENDS "${cjk_font}" "${page_words}")
set(web_link_depends
    "${CMAKE_CURRENT_SOURCE_DIR}/web/shell.html;${CMAKE_CURRENT_SOURCE_DIR}/web/page.js;${cjk_font};${page_words}")

set(web_link_options
  -sUSE_GLFW=3
  -sMIN_WEBGL_VERSION=2
  -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=2GB                  # an 8K screenshot is 133 MB of pixels, and its PNG more
  -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_lightlab_save_state,_lightlab_wake,_lightlab_accessible_input,_lightlab_accessible_text,_lightlab_keyboard_to_view,_lightlab_tr,_lightlab_missing_glyphs
  -sEXPORTED_RUNTIME_METHODS=FS,UTF8ToString,stringToUTF8,lengthBytesUTF8
  -sMINIFY_HTML=0                       # Debian's patched HTML minifier crashes (web-notes)
  --shell-file "${CMAKE_CURRENT_SOURCE_DIR}/web/shell.html"
  # SHELL: keeps each --pre-js with its file (CMake drops a repeated option).
  "SHELL:--pre-js ${page_words}"
  "SHELL:--pre-js ${CMAKE_CURRENT_SOURCE_DIR}/web/page.js"
  "--embed-file=${LIGHTLAB_WEB_FONT}@${LIGHTLAB_WEB_FONT}"
  "--embed-file=${cjk_font}@${LIGHTLAB_WEB_CJK_PAGE_PATH}")

# The site: index.html, index.js, index.wasm, for any static host.
add_executable(lightlab_web web/web_main.cpp "${embedded_cpp}")
target_link_libraries(lightlab_web PRIVATE lightlab_web_app lightlab_warnings)
target_link_options(lightlab_web PRIVATE ${web_link_options})
add_dependencies(lightlab_web lightlab_web_page_files)
set_target_properties(lightlab_web PROPERTIES OUTPUT_NAME index SUFFIX ".html"
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/site"
  LINK_DEPENDS "${web_link_depends}")

# One self-contained file (script and wasm inlined) that opens from file://
# with no server: for a course page, a mail or a USB stick.
add_executable(lightlab_web_single web/web_main.cpp "${embedded_cpp}")
target_link_libraries(lightlab_web_single PRIVATE lightlab_web_app lightlab_warnings)
target_link_options(lightlab_web_single PRIVATE ${web_link_options} -sSINGLE_FILE=1)
add_dependencies(lightlab_web_single lightlab_web_page_files)
set_target_properties(lightlab_web_single PROPERTIES OUTPUT_NAME lightlab SUFFIX ".html"
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}"
  LINK_DEPENDS "${web_link_depends}")

# A variant of the site with other shaders embedded: each file in
# LIGHTLAB_WEB_VARIANT_SHADER_DIR replaces shaders/'s of the same name, into
# build-web/site-variant/ (target lightlab_web_variant, not built by default).
# The browser tests embed a deliberately broken shader this way and check
# that their comparison with the CPU reference fails
# (tests/web/build_broken_variant.sh). Only the embedded shaders and the link
# are redone; the link is -O1 (no wasm-opt), for speed.
set(LIGHTLAB_WEB_VARIANT_SHADER_DIR "" CACHE PATH "Shaders replacing shaders/'s in the site variant (tests)")
if(LIGHTLAB_WEB_VARIANT_SHADER_DIR)
  set(variant_args "")
  set(variant_paths "")
  foreach(f IN LISTS LIGHTLAB_SHADER_FILES)
    set(p "${PROJECT_SOURCE_DIR}/shaders/${f}")
    if(EXISTS "${LIGHTLAB_WEB_VARIANT_SHADER_DIR}/${f}")
      set(p "${LIGHTLAB_WEB_VARIANT_SHADER_DIR}/${f}")
    endif()
    list(APPEND variant_args "${f}=${p}")
    list(APPEND variant_paths "${p}")
  endforeach()
  string(REPLACE ";" "\\;" variant_list "${variant_args}")
  set(variant_cpp "${CMAKE_CURRENT_BINARY_DIR}/variant_embedded_shaders.cpp")
  add_custom_command(
    OUTPUT "${variant_cpp}"
    COMMAND ${CMAKE_COMMAND} "-DFILES=${variant_list}" "-DOUTPUT=${variant_cpp}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
    DEPENDS ${variant_paths} "${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake"
    COMMENT "Embedding the variant's shaders (${LIGHTLAB_WEB_VARIANT_SHADER_DIR})")
  add_executable(lightlab_web_variant EXCLUDE_FROM_ALL web/web_main.cpp "${variant_cpp}")
  target_link_libraries(lightlab_web_variant PRIVATE lightlab_web_app lightlab_warnings)
  target_link_options(lightlab_web_variant PRIVATE ${web_link_options} -O1)
  add_dependencies(lightlab_web_variant lightlab_web_page_files)
  set_target_properties(lightlab_web_variant PROPERTIES OUTPUT_NAME index SUFFIX ".html"
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/site-variant"
    LINK_DEPENDS "${web_link_depends}")
endif()

# What a desktop and a Debian system need besides the binary: the menu entry,
# its icon, a MIME type for scene files and the man page, installed under
# GNUInstallDirs' folders; and CPack's .deb. `bash scripts/package.sh` makes
# the package, tests/packaging/package_test.sh checks it as a user gets it.
# Added by the top-level CMakeLists.txt only with LIGHTLAB_BUILD_APP.

# Man page: the version filled in, then gzipped as Debian installs man pages
# (-n: no file name or time in the header, so rebuilds give the same bytes).
configure_file(lightlab.1.in "${CMAKE_CURRENT_BINARY_DIR}/lightlab.1" @ONLY)
find_program(LIGHTLAB_GZIP gzip)
if(LIGHTLAB_GZIP)
  set(man_page "${CMAKE_CURRENT_BINARY_DIR}/lightlab.1.gz")
  add_custom_command(
    OUTPUT "${man_page}"
    COMMAND "${LIGHTLAB_GZIP}" -9 -n -c lightlab.1 > lightlab.1.gz
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/lightlab.1"
    COMMENT "Compressing the man page")
else()
  set(man_page "${CMAKE_CURRENT_BINARY_DIR}/lightlab.1")
endif()

# Icon: the hand-written SVG, and PNGs rendered from it for the sizes that
# menus and panels ask the hicolor theme for (rsvg-convert, Debian's
# librsvg2-bin, which scripts/install-deps.sh installs).
set(LIGHTLAB_ICON_SIZES 16 22 24 32 48 64 128 256)
find_program(LIGHTLAB_RSVG_CONVERT rsvg-convert)
set(icon_pngs "")
if(LIGHTLAB_RSVG_CONVERT)
  foreach(size IN LISTS LIGHTLAB_ICON_SIZES)
    set(folder "${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}")
    add_custom_command(
      OUTPUT "${folder}/lightlab.png"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${folder}"
      COMMAND "${LIGHTLAB_RSVG_CONVERT}" -w ${size} -h ${size} -o "${folder}/lightlab.png"
              "${CMAKE_CURRENT_SOURCE_DIR}/lightlab.svg"
      DEPENDS lightlab.svg
      COMMENT "Rendering the ${size}x${size} icon"
      VERBATIM)
    list(APPEND icon_pngs "${folder}/lightlab.png")
    install(FILES "${folder}/lightlab.png" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
  endforeach()
else()
  message(STATUS "rsvg-convert not found (Debian: librsvg2-bin): only the scalable icon will be installed")
endif()
add_custom_target(lightlab_packaging_files ALL DEPENDS "${man_page}" ${icon_pngs})

install(FILES lightlab.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES lightlab.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
install(FILES lightlab-mime.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME lightlab.xml)
install(FILES "${man_page}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")

# The .deb. Its library dependencies are whatever dpkg-shlibdeps finds the
# binary linked against; the font is a file it opens by path, so it is named
# here. Menus, the MIME database, icon caches and man-db are refreshed by the
# triggers of Debian's own packages, so there are no maintainer scripts.
set(LIGHTLAB_PACKAGE_MAINTAINER "LightLab maintainers <maintainers@users.noreply.lightlab.example>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lightlab)
set(CPACK_PACKAGE_VENDOR LightLab)
set(CPACK_PACKAGE_CONTACT "${LIGHTLAB_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive explorer of Phong and Blinn-Phong lighting for teaching")
# The long description as dpkg shows it: lines of at most 80 columns, one
# empty line between paragraphs (CPack indents them and writes " .").
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "LightLab shows, live, what the lighting slides of a computer graphics\n"
  "course say: why normals need the inverse transpose of the model matrix,\n"
  "how a point light's direction changes across a surface, what the Phong\n"
  "specular exponent and distance attenuation do, and how Blinn-Phong's\n"
  "halfway vector differs from Phong's reflection vector. A lecturer puts the\n"
  "viewer on the projector; students explore the parameters themselves.\n"
  "\n"
  "`lightlab render` draws the same scenes to PNG files with no window and no\n"
  "display (EGL surfaceless; Mesa's llvmpipe is enough), for slides and\n"
  "handouts. Every PNG carries its scene, so it opens again as that scene.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# education: it is courseware first; Debian's graphics section holds image
# editors and viewers.
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS fonts-dejavu-core)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
include(CPack)

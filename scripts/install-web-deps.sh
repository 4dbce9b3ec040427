#!/usr/bin/env bash
# Installs the Debian 12 packages the browser build and its tests need, beside
# the desktop's (scripts/install-deps.sh):
#   emscripten          emcc/emcmake 3.1.6 with Debian's prebuilt, frozen cache
#   chromium            headless Chromium with software WebGL2 for the page tests
#   tidy                HTML Tidy: validates the page `lightlab export-webgl` writes
#                       (tests/web/export_webgl_test.mjs)
#   curl xz-utils bzip2 patch   scripts/fetch-web-sources.sh: download, unpack
#                       (.tar.xz, .tar.bz2) and apply Debian's libpng patches
#   cmake ninja-build   the build itself (emcmake cmake -G Ninja)
#   libglm-dev nlohmann-json3-dev libstb-dev libtinygltf-dev libcli11-dev
#                       header-only libraries third_party/web links into the
#                       Emscripten build (the desktop list has them too; listed
#                       here so this script is enough for a web-only machine)
#   fonts-noto-cjk fonttools   the page's Chinese glyphs: Noto Sans CJK SC cut
#                       down at build time (pyftsubset) to the characters
#                       po/zh_CN.po uses (app/web/web.cmake)
# Idempotent: when everything is present it only runs dpkg-query and exits;
# apt-get update runs only when something has to be installed.
set -euo pipefail

# With recommends, as the prototype that proved them here installed them
# (web-notes.md); the desktop list stays without.
packages=(
  emscripten chromium tidy
  curl xz-utils bzip2 patch
  cmake ninja-build
  libglm-dev nlohmann-json3-dev libstb-dev libtinygltf-dev libcli11-dev
  fonts-noto-cjk fonttools
)

bash "$(dirname "${BASH_SOURCE[0]}")/apt-install-missing.sh" install-web-deps --with-recommends "${packages[@]}"

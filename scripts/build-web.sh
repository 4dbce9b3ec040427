#!/usr/bin/env bash
# Builds LightLab for the browser: installs what is missing (Emscripten,
# Chromium for the tests), fetches the pinned Debian sources of Dear ImGui,
# zlib and libpng, and compiles the viewer to WebAssembly into build-web/:
#   build-web/site/        index.html, index.js, index.wasm: the static site
#                          (nothing is fetched from another host at run time)
#   build-web/lightlab.html  the same page as one self-contained file, for file://
# Warnings are not errors here: wasm32 has a 32-bit size_t, and the glTF
# reader's 64-bit sizes (checked against limits before use) warn on it.
# Usage: scripts/build-web.sh [extra CMake arguments]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-web-deps.sh
bash scripts/fetch-web-sources.sh "$root/build-web/sources"
# Debian's Emscripten tools run under node and find their modules (acorn)
# through NODE_PATH when the node first on PATH is not Debian's.
export NODE_PATH=/usr/share/nodejs
emcmake cmake -S . -B build-web -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_WARNINGS_AS_ERRORS=OFF \
  -DLIGHTLAB_WEB_SOURCES="$root/build-web/sources" "$@" >/dev/null
cmake --build build-web -j"$(nproc)"
echo "build-web: site in $root/build-web/site/ (index.html), single file $root/build-web/lightlab.html"

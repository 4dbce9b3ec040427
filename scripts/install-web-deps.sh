#!/usr/bin/env bash
# Installs the Debian 12 packages the browser build and its tests need, beside
# the desktop's (scripts/install-deps.sh):
#   emscripten          emcc/emcmake 3.1.6 with Debian's prebuilt, frozen cache
#   chromium            headless Chromium with software WebGL2 for the page tests
#   curl xz-utils bzip2 patch   scripts/fetch-web-sources.sh: download, unpack
#                       (.tar.xz, .tar.bz2) and apply Debian's libpng patches
#   cmake ninja-build   the build itself (emcmake cmake -G Ninja)
#   libglm-dev nlohmann-json3-dev libstb-dev libtinygltf-dev libcli11-dev
#                       header-only libraries third_party/web links into the
#                       Emscripten build (the desktop list has them too; listed
#                       here so this script is enough for a web-only machine)
# Idempotent: when everything is present it only runs dpkg-query and exits;
# apt-get update runs only when something has to be installed.
set -euo pipefail

packages=(
  emscripten chromium
  curl xz-utils bzip2 patch
  cmake ninja-build
  libglm-dev nlohmann-json3-dev libstb-dev libtinygltf-dev libcli11-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-web-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"

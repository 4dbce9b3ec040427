#!/usr/bin/env bash
# Builds LightLab's Debian package with CPack: a Release build in
# build-package/, or the build tree named by the first argument or
# LIGHTLAB_PACKAGE_BUILD_DIR (CI packages the tree its tests just built, so
# nothing is compiled twice). Installs what is missing first. The .deb's
# dependencies come from dpkg-shlibdeps. Prints the .deb's path last.
#   bash scripts/package.sh [BUILD_DIR]
#   sudo apt install ./build-package/lightlab_*.deb
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
tree="${1:-${LIGHTLAB_PACKAGE_BUILD_DIR:-build-package}}"
tree="$(mkdir -p "$tree" && cd "$tree" && pwd)"
# Warnings are gated by CI's build (scripts/build.sh, -Werror); here, as in
# the sanitizer build, they do not stop the build: GCC 12 at -O3 reports
# -Wstringop-overflow inside std::vector that -O2 does not.
if [ ! -f "$tree/CMakeCache.txt" ]; then
  cmake -S . -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_BUILD_TESTS=OFF >/dev/null
fi
cache() { sed -n "s/^$1:[A-Z]*=//p" "$tree/CMakeCache.txt"; }
if [ "$(cache CMAKE_HOME_DIRECTORY)" != "$root" ]; then
  echo "package: $tree is a build of $(cache CMAKE_HOME_DIRECTORY), not of $root" >&2
  exit 1
fi
if [ "$(cache LIGHTLAB_BUILD_APP)" = OFF ]; then
  echo "package: $tree is configured without the app (LIGHTLAB_BUILD_APP=OFF); nothing to package" >&2
  exit 1
fi
case "$(cache LIGHTLAB_SHADERS_FROM_SOURCE)" in
  ON | on | TRUE | true | 1)
    echo "package: note: $tree reads shaders from $root/shaders when that folder exists" \
      "(LIGHTLAB_SHADERS_FROM_SOURCE); for a package to hand out, use the default build-package/" >&2
    ;;
esac
cmake --build "$tree" -j"$(nproc)" >&2
# cpack's own log is short; the package's path is the line that says "generated".
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
(cd "$tree" && cpack -G DEB) | tee "$log" >&2
deb="$(sed -n 's/^CPack: - package: \(.*\.deb\) generated\.$/\1/p' "$log" | tail -1)"
if [ -z "$deb" ] || [ ! -f "$deb" ]; then
  echo "package: cpack reported no .deb" >&2
  exit 1
fi
echo "$deb"

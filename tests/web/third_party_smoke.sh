#!/usr/bin/env bash
# Smoke test of the browser build's third-party part (third_party/web):
# fetches the pinned Debian sources (a no-op when present), builds
# tests/web/smoke with emcmake into build-web-smoke/ and runs the program
# under node. Prints OK on success; any failed check exits non-zero.
#
#   bash tests/web/third_party_smoke.sh
#
# Environment: LIGHTLAB_WEB_SOURCES (default build-web/sources), NODE (default node).
set -euo pipefail
cd "$(dirname "$0")/../.."

sources="${LIGHTLAB_WEB_SOURCES:-build-web/sources}"
build="build-web-smoke"
node="${NODE:-node}"

for tool in emcmake emcc cmake ninja "$node"; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "third_party_smoke: '$tool' is missing; run scripts/install-web-deps.sh" >&2
    exit 1
  fi
done

# Debian's emcc runs its JS tools (acorn, for -O2 and up) with whatever node
# is first on PATH; a non-Debian node finds Debian's modules only this way.
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"

bash scripts/fetch-web-sources.sh "$sources"

# Release: the optimised link path (wasm-opt, the JS minifier) is the one
# the site uses, so the smoke test goes through it too.
emcmake cmake -G Ninja -S tests/web/smoke -B "$build" \
  -DCMAKE_BUILD_TYPE=Release \
  -DLIGHTLAB_WEB_SOURCES="$(cd "$sources" && pwd)" >/dev/null
cmake --build "$build"

# Node 20 cannot start Emscripten 3.1.6's output with its fetch() enabled
# (it tries to fetch the .wasm by URL instead of reading the file).
"$node" --no-experimental-fetch "$build/lightlab_web_smoke.js"
echo OK

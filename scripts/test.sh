#!/usr/bin/env bash
# Sets everything up, builds, and runs every test: CTest (core, GL, CLI,
# glTF, the viewer's end-to-end tests under Xvfb, soak), then the web page's
# tests in headless Chromium (tests/web/run_web_tests.sh: builds the site
# with Emscripten, installing it and Chromium when missing).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure --no-tests=error -j"$(nproc)"
bash "$root/tests/web/run_web_tests.sh"

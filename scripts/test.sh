#!/usr/bin/env bash
# Sets everything up, builds, and runs every test (CTest: core, GL, CLI,
# glTF and the viewer's end-to-end test under Xvfb).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure --no-tests=error -j"$(nproc)"

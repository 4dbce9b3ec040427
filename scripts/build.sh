#!/usr/bin/env bash
# Installs what is missing, then configures and builds LightLab into build/.
# Warnings are errors: this is the configuration CI tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_BUILD_TESTS=ON -DLIGHTLAB_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build build -j"$(nproc)"

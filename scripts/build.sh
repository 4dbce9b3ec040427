#!/usr/bin/env bash
# Installs what is missing, then configures and builds LightLab into build/.
# Warnings are errors: this is the configuration CI tests.
# A development build: it reads shaders/ from this source tree, so the viewer
# (scripts/run.sh) reloads a shader when it is saved, or with F5. The
# embedded copy stays in the binary for any file not found there, and a
# build without the option (the default; scripts/package.sh) uses only it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
# -g1 (line tables: a backtrace's file:line) rather than -g: debug info was
# a quarter of the compile time of core's largest files (scene_json.cpp: 34 s
# against 25.5 s); for gdb's locals, configure a Debug tree.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DLIGHTLAB_BUILD_TESTS=ON -DLIGHTLAB_WARNINGS_AS_ERRORS=ON -DLIGHTLAB_SHADERS_FROM_SOURCE=ON >/dev/null
cmake --build build -j"$(nproc)"

#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# with leak checking, in build-asan/. Any report fails the run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
# -O1 keeps the instrumented suite fast enough for CI; frame pointers keep stacks readable;
# -g1 (line tables) is all a sanitizer report needs for file:line and builds
# in 175 s instead of 245 s with full -g on CI's 2 cores.
# Warnings are gated by the plain build (scripts/build.sh, -Werror); here GCC's
# instrumented -O1 adds false -Wclobbered / -Wmaybe-uninitialized reports
# around libpng's setjmp and <regex>, so they do not stop this build.
flags="-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG= -DLIGHTLAB_BUILD_TESTS=ON -DLIGHTLAB_WARNINGS_AS_ERRORS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$(nproc)"
# Mesa's llvmpipe and the system libraries keep some allocations until exit;
# the suppressions name only those libraries, never LightLab's code.
# intercept_tls_get_addr=0: GCC 12's runtime (fixed in GCC 14 / LLVM 17)
# misreads a dynamic TLS block of a dlopen'ed library (Mesa's driver) as an
# old glibc header when its address happens to end in the header's size, and
# LeakSanitizer's tracer then dies with "Tracer caught signal 11" after a
# passing test: seen here on 2 of 53 GL tests in one run, none in 4 runs with
# the option.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The soak test measures RSS, which ASan's quarantine of freed memory makes
# meaningless; under the sanitizers LeakSanitizer checks leaks instead, and the
# soak runs in the plain build (scripts/test.sh).
ctest --test-dir build-asan --output-on-failure --no-tests=error -j"$(nproc)" -LE "e2e|soak" "$@"
# The viewer under Xvfb: glfwTerminate closes the X display and Mesa unloads
# its GLX driver before LeakSanitizer runs, so the driver's own exit-time
# allocations have no symbols left to suppress them by. Leak checking is off
# for these tests only; every other ASan and UBSan check stays fatal, and the
# code they share with the headless tests is leak-checked above.
# Four of the ten, for CI's time: the viewer's own paths (views,
# screenshots, the probe, split view, glTF drop, undo, presentation mode,
# hot reload), the large model's worker thread and the keyboard's paths
# (F6 through ImGui's navigation, the view's keys; 25 s). The lesson, challenge,
# exercise, Teach and animation-export e2e tests (about 2½ minutes under
# ASan) run in the plain build only; the code behind them is in the unit and
# GL tests above, which run here in full.
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --test-dir build-asan --output-on-failure --no-tests=error -L e2e \
  -R '^(viewer_e2e|viewer_tools_e2e|large_model_e2e|keyboard_e2e)$' "$@"

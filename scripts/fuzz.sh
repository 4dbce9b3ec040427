#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each on its
# seed corpus for a bounded time, both at once. Any crash, leak, timeout or
# sanitizer report fails. New inputs go to a scratch folder; the seeds in
# fuzz/corpus/ are kept in the repository.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
cd "$root"
bash scripts/install-deps.sh
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_BUILD_FUZZERS=ON \
  -DLIGHTLAB_BUILD_TESTS=OFF -DLIGHTLAB_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target scene_fuzzer gltf_fuzzer
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
run() {
  local name="$1" seeds="$2"
  mkdir -p "$scratch/$name" "$scratch/$name-artifacts"
  if ! "build-fuzz/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$scratch/$name-artifacts/" "$scratch/$name" "$seeds" >"$scratch/$name.log" 2>&1; then
    echo "fuzz: $name FAILED; the input that broke it:"
    ls "$scratch/$name-artifacts"
    tail -60 "$scratch/$name.log"
    return 1
  fi
  echo "fuzz: $name: $(grep -m1 -o 'Done [0-9]* runs in [0-9]* second(s)' "$scratch/$name.log"), no crash"
}
run scene_fuzzer fuzz/corpus/scene & scene=$!
run gltf_fuzzer fuzz/corpus/gltf & gltf=$!
status=0
wait "$scene" || status=1
wait "$gltf" || status=1
exit "$status"

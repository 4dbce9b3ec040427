#!/usr/bin/env bash
# Runs every benchmark and prints one table per benchmark; JSON results go to
# bench-results/ (or $1). Builds a Release tree in build-bench/ first, and the
# web build (build-web/, scripts/build-web.sh) when it is missing.
#   [LIGHTLAB_BENCH_BEFORE=OLD/lightlab] bash bench/run.sh [RESULTS_DIR] [FRAMES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="$(realpath -m "${1:-$root/bench-results}")"
frames="${2:-300}"
mkdir -p "$results"
cd "$root"
bash scripts/install-deps.sh
cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_BUILD_BENCHMARKS=ON -DLIGHTLAB_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench -j"$(nproc)"
unset DISPLAY

echo "== machine"
echo "$(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo
echo "== core shading throughput (points per second)"
build-bench/bench/lightlab_core_bench --benchmark_out="$results/core_shading.json" --benchmark_out_format=json \
  --benchmark_counters_tabular=true
echo
echo "== frame time, headless 1280x720, lighting vs pass-through"
build-bench/bench/lightlab_frame_time_bench --frames "$frames" --json "$results/frame_time.json"
echo
echo "== headless render latency, 1920x1080"
bash bench/render_latency.sh build-bench 15 "$results/render_latency.json"
echo
echo "== animated exports, 1920x1080: seconds per frame (MP4, GIF, PNG frames) beside one still"
bash bench/animation_export.sh build-bench 30 "$results/animation_export.json"
if [ -x bench/viewer_idle.sh ]; then
  echo
  echo "== viewer idle CPU"
  bash bench/viewer_idle.sh build-bench/app/lightlab 10 | tee "$results/viewer_idle.txt"
fi
echo
echo "== viewer frames per second while dragging (Xvfb): the α slider in the 1280x720 window and at 1920x1080"
echo "   full screen, the mouse over the panels, a 1M-triangle glTF orbited in the 1280x720 window; process start"
echo "   to first frame"
# LIGHTLAB_BENCH_BEFORE names another lightlab binary (built at an older
# commit) to run in turn with this one: before/after figures of one run.
python3 bench/viewer_frames.py --lightlab build-bench/app/lightlab --fullscreen --hover \
  --glb-writer build-bench/bench/lightlab_load_time_bench ${LIGHTLAB_BENCH_BEFORE:+--before "$LIGHTLAB_BENCH_BEFORE"} \
  --json "$results/viewer_frames.json"
if command -v heaptrack >/dev/null; then
  echo
  echo "== heap allocations a frame while α is dragged (heaptrack)"
  python3 bench/frame_allocations.py --lightlab build-bench/app/lightlab | tee "$results/frame_allocations.txt"
fi
echo
echo "== web page: size, navigation to first frame, fps dragging α (headless Chromium, SwiftShader WebGL2, 1280x720), beside the desktop"
# The web build is used as it is when it is there (scripts/build-web.sh makes it).
if [ ! -f build-web/site/index.html ] || [ ! -f build-web/lightlab.html ]; then
  bash scripts/build-web.sh
fi
bash scripts/install-web-deps.sh
[ -d tests/web/node_modules/puppeteer-core ] || (cd tests/web && npm ci --no-audit --no-fund)
node bench/web_bench.mjs --lightlab build-bench/app/lightlab --json "$results/web.json" \
  --desktop-json "$results/viewer_frames.json"
if [ -x build-bench/bench/lightlab_load_time_bench ]; then
  echo
  echo "== glTF load time"
  build-bench/bench/lightlab_load_time_bench --json "$results/load_time.json"
fi
echo
echo "results in $results"

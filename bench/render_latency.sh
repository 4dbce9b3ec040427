#!/usr/bin/env bash
# Headless render latency: `lightlab render` of the slides' point-lighted cube
# at 1920x1080, process start to PNG written, against the minimal EGL program
# (bench/minimal_render.cpp) that draws the same cube with the same shaders
# into the same PNG. Both run alternately in one session; medians reported.
#   bench/render_latency.sh BUILD_DIR [RUNS] [JSON_OUT]
set -euo pipefail
build="${1:-build-bench}"
runs="${2:-15}"
json="${3:-render_latency.json}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
unset DISPLAY
ns() { date +%s%N; }
lightlab=() ; minimal=()
for _ in $(seq "$runs"); do
  t0=$(ns); "$build/app/lightlab" render builtin:slides-point-lighted-cube -o "$out/a.png" --width 1920 --height 1080 >/dev/null; t1=$(ns)
  "$build/bench/lightlab_minimal_render" "$out/b.png"; t2=$(ns)
  lightlab+=($(( (t1 - t0) / 1000 ))); minimal+=($(( (t2 - t1) / 1000 )))
done
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
ml=$(median "${lightlab[@]}"); mm=$(median "${minimal[@]}")
cmp -s "$out/a.png" "$out/b.png" && same="identical" || same="DIFFERENT"
ratio=$(awk -v a="$ml" -v b="$mm" 'BEGIN {printf "%.2f", a / b}')
printf '%-34s %10s\n' "headless render 1920x1080" "median ms"
printf '%-34s %10.1f\n' "lightlab render" "$(awk -v a="$ml" 'BEGIN {print a/1000}')"
printf '%-34s %10.1f\n' "minimal EGL program (floor)" "$(awk -v a="$mm" 'BEGIN {print a/1000}')"
printf '%-34s %10s\n' "ratio" "$ratio"
printf '%-34s %10s\n' "PNG files" "$same"
cat > "$json" <<JSON
{"runs": $runs, "lightlab_ms": $(awk -v a="$ml" 'BEGIN {print a/1000}'), "minimal_ms": $(awk -v a="$mm" 'BEGIN {print a/1000}'), "ratio": $ratio, "png_identical": $([ "$same" = identical ] && echo true || echo false)}
JSON

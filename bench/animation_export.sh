#!/usr/bin/env bash
# Animated exports (issue 12): seconds per frame of `lightlab render --animate`
# at 1920x1080 to MP4, GIF and PNG frames, beside the still render of one
# frame, all in one run. Each export is of FRAMES frames of the default
# sphere with α swept 1..1000:log; its per-frame cost is
#   (export of FRAMES frames − export of 1 frame) / (FRAMES − 1),
# which leaves out process start, the EGL context and shader builds (the
# still's figure includes them: it is what one `lightlab render` costs).
#   bench/animation_export.sh BUILD_DIR [FRAMES] [JSON_OUT]
set -euo pipefail
build="${1:-build-bench}"
frames="${2:-30}"
json="${3:-animation_export.json}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
unset DISPLAY
lightlab="$build/app/lightlab"
size=(--width 1920 --height 1080)
sweep=(--animate 'objects[0].material.shininess=1..1000:log' --fps 30)
ns() { date +%s%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", (b - a) / 1e9}'; }

t0=$(ns); "$lightlab" render builtin:default "${size[@]}" -o "$out/still.png" >/dev/null; t1=$(ns)
still=$(seconds "$t0" "$t1")

# export FORMAT N: seconds for N frames to OUT.FORMAT (or a folder for png)
export_seconds() {
  local format="$1" n="$2" target
  if [ "$format" = png ]; then
    target="$out/frames-$n/"
    mkdir -p "$target"
  else
    target="$out/anim-$n.$format"
  fi
  local a b
  a=$(ns)
  "$lightlab" render builtin:default "${size[@]}" "${sweep[@]}" --frames "$n" -o "$target" >/dev/null 2>&1
  b=$(ns)
  seconds "$a" "$b"
}

printf '%-40s %12s %12s\n' "1920x1080, default sphere" "s / frame" "file"
printf '%-40s %12s %12s\n' "still PNG (one lightlab render)" "$still" "$(du -h "$out/still.png" | cut -f1)"
declare -A per
for format in png mp4 gif; do
  one=$(export_seconds "$format" 1)
  many=$(export_seconds "$format" "$frames")
  per[$format]=$(awk -v a="$one" -v b="$many" -v n="$frames" 'BEGIN {printf "%.3f", (b - a) / (n - 1)}')
  if [ "$format" = png ]; then
    file="$(du -sh "$out/frames-$frames" | cut -f1)"
  else
    file="$(du -h "$out/anim-$frames.$format" | cut -f1)"
  fi
  printf '%-40s %12s %12s\n' "$format export, $frames frames (${many} s in all)" "${per[$format]}" "$file"
done
cat > "$json" <<JSON
{"frames": $frames, "width": 1920, "height": 1080, "still_s": $still, "png_s_per_frame": ${per[png]}, "mp4_s_per_frame": ${per[mp4]}, "gif_s_per_frame": ${per[gif]}}
JSON

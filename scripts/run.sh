#!/usr/bin/env bash
# Sets everything up, builds, and opens the viewer on the default scene
# (or on the scene file given). With no display it says how to render
# headless and renders the default scene to lightlab-default.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$root/build/app/lightlab" "$@"
fi
cat <<MSG
No display (neither DISPLAY nor WAYLAND_DISPLAY is set), so the viewer window cannot open.
LightLab renders without a display too; for example:
  $root/build/app/lightlab render builtin:default -o lightlab-default.png
  $root/build/app/lightlab render my-scene.json -o out.png --width 1920 --height 1080
  $root/build/app/lightlab render builtin:default --sweep 'objects[0].material.shininess=1,10,100,1000' -o ./
Rendering the default scene now:
MSG
"$root/build/app/lightlab" render builtin:default -o lightlab-default.png

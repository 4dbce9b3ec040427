#!/usr/bin/env bash
# The broken-shader variant of the site for the browser tests (test c): a copy
# of shaders/lighting.glsl with Phong and Blinn-Phong swapped (the mistake
# tests/gl's phong_blinn_swapped variant makes) embedded into
# build-web/site-variant/ by the target lightlab_web_variant (app/web/web.cmake).
# Reuses build-web/'s objects: only the embedded shaders and the link are redone.
# Fails if the text to replace is not in the shader, so a renamed variable
# cannot make the test pass vacuously. Run after scripts/build-web.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root="$(pwd)"
folder="$root/build-web/broken-shaders"
correct='LIGHTLAB_LIGHTING_MODEL == LIGHTLAB_MODEL_PHONG'
broken='LIGHTLAB_LIGHTING_MODEL != LIGHTLAB_MODEL_PHONG'
if ! grep -qF "$correct" shaders/lighting.glsl; then
  echo "build_broken_variant: '$correct' is not in shaders/lighting.glsl" >&2
  exit 1
fi
mkdir -p "$folder"
sed "s/$correct/$broken/" shaders/lighting.glsl > "$folder/lighting.glsl.new"
# Written only when it changed, so an unchanged variant is not relinked.
if cmp -s "$folder/lighting.glsl.new" "$folder/lighting.glsl"; then
  rm "$folder/lighting.glsl.new"
else
  mv "$folder/lighting.glsl.new" "$folder/lighting.glsl"
fi
export NODE_PATH=/usr/share/nodejs
cmake -S . -B build-web -DLIGHTLAB_WEB_VARIANT_SHADER_DIR="$folder" >/dev/null
cmake --build build-web --target lightlab_web_variant
echo "build_broken_variant: build-web/site-variant/ (lighting.glsl: '$broken')"

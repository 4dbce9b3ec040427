#!/usr/bin/env bash
# Builds the web page (scripts/build-web.sh) and serves build-web/site/ on
# http://127.0.0.1:8080/ (PORT=... to change it) until Ctrl+C. Any static
# host serves the same folder; wasm needs its MIME type, application/wasm,
# which Python's server sends.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build-web.sh"
port="${PORT:-8080}"
echo "LightLab: http://127.0.0.1:$port/   (single file, no server needed: $root/build-web/lightlab.html)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$root/build-web/site"

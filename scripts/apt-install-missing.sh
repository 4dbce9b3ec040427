#!/usr/bin/env bash
# Installs those of the given Debian packages that are missing; the one
# installer behind scripts/install-deps.sh and scripts/install-web-deps.sh.
# Idempotent: when everything is present it only runs dpkg-query and exits;
# apt-get update runs only when something has to be installed.
#   scripts/apt-install-missing.sh WHO [--with-recommends] PACKAGE...
set -euo pipefail
who="$1"
shift
recommends=(--no-install-recommends)
if [ "${1:-}" = "--with-recommends" ]; then
  recommends=()
  shift
fi

missing=()
for p in "$@"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "$who: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q "${recommends[@]}" "${missing[@]}"

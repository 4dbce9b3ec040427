#!/usr/bin/env bash
# The Debian package as a user gets it. Builds it with scripts/package.sh
# (in BUILD_DIR if given: CI passes the tree its tests built), or takes the
# .deb given, unpacks it into a scratch root with dpkg-deb -x and checks:
# the control fields, dependencies from dpkg-shlibdeps, the exact file list,
# `lightlab --version` and a headless render from the unpacked binary (run
# away from the source tree, with the built-in shaders), the desktop entry
# (desktop-file-validate), the man page (groff and man with warnings on), the
# MIME type (update-mime-database) and the icons.
#   bash tests/packaging/package_test.sh [BUILD_DIR | FILE.deb]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if [[ "${1:-}" == *.deb ]]; then
  deb="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
else
  deb="$(bash "$root/scripts/package.sh" "$@")"
fi

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() {
  echo "package_test: FAIL: $*" >&2
  failures=$((failures + 1))
}
pass() { echo "package_test: ok: $*"; }

# --- Control fields
field() { dpkg-deb -f "$deb" "$1"; }
version="$(field Version)"
[ "$(field Package)" = lightlab ] || fail "Package is '$(field Package)', expected lightlab"
[ "$(field Section)" = education ] || fail "Section is '$(field Section)'"
[ "$(field Architecture)" = "$(dpkg --print-architecture)" ] || fail "Architecture is '$(field Architecture)'"
[[ "$(field Maintainer)" == *"<"*"@"*">" ]] || fail "Maintainer '$(field Maintainer)' has no address"
description="$(field Description)"
[ "$(printf '%s\n' "$description" | wc -l)" -gt 2 ] || fail "Description has no long description: $description"
depends="$(field Depends)"
# The libraries the binary links, as dpkg-shlibdeps names them, and the font
# it opens by path: a package without them installs but does not run.
depends_names="$(printf '%s\n' "$depends" | tr ',|' '\n' | sed 's/(.*//; s/[[:space:]]//g')"
for name in libc6 libstdc++6 libglfw3 libegl1 libepoxy0 libpng16-16 fonts-dejavu-core; do
  printf '%s\n' "$depends_names" | grep -qxF "$name" || fail "Depends lacks $name: $depends"
done
pass "control: lightlab $version, Depends: $depends"

# --- Contents: exactly these files, owned by root, with these modes
expected="$scratch/expected"
{
  echo "-rwxr-xr-x ./usr/bin/lightlab"
  echo "-rw-r--r-- ./usr/share/applications/lightlab.desktop"
  for size in 16 22 24 32 48 64 128 256; do
    echo "-rw-r--r-- ./usr/share/icons/hicolor/${size}x${size}/apps/lightlab.png"
  done
  echo "-rw-r--r-- ./usr/share/icons/hicolor/scalable/apps/lightlab.svg"
  echo "-rw-r--r-- ./usr/share/man/man1/lightlab.1.gz"
  echo "-rw-r--r-- ./usr/share/mime/packages/lightlab.xml"
} | sort >"$expected"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ { print $1, $6 }' | sort >"$scratch/actual"
if ! diff -u "$expected" "$scratch/actual" >"$scratch/contents.diff"; then
  fail "files in the package differ from the expected list (- expected, + packaged):"
  cat "$scratch/contents.diff" >&2
fi
if dpkg-deb -c "$deb" | awk '{ print $2 }' | grep -v '^root/root$' >/dev/null; then
  fail "files not owned by root/root: $(dpkg-deb -c "$deb" | awk '$2 != "root/root"' | head -3)"
fi
pass "contents: $(wc -l <"$scratch/actual") files"

# --- Unpack as dpkg would and run the binary from there
pkgroot="$scratch/root"
dpkg-deb -x "$deb" "$pkgroot"
bin="$pkgroot/usr/bin/lightlab"
if readelf -d "$bin" | grep -E 'RPATH|RUNPATH' >/dev/null; then
  fail "the binary has a run path: $(readelf -d "$bin" | grep -E 'RPATH|RUNPATH')"
fi
if ldd "$bin" | grep 'not found' >/dev/null; then
  fail "libraries not found: $(ldd "$bin" | grep 'not found')"
fi
if readelf -S "$bin" | grep -F .debug_info >/dev/null; then
  fail "the binary is not stripped"
fi
mkdir -p "$scratch/home" "$scratch/work"
# Away from the source tree, with a home of its own, and LIGHTLAB_SHADER_DIR
# at an empty folder so the shaders can only come from the binary.
run_lightlab() {
  (cd "$scratch/work" && env HOME="$scratch/home" XDG_CONFIG_HOME= LIGHTLAB_SHADER_DIR="$scratch/no-shaders" \
    "$bin" "$@")
}
if out="$(run_lightlab --version 2>&1)" && [ "$out" = "lightlab $version" ]; then
  pass "--version: $out"
else
  fail "--version printed '$out', expected 'lightlab $version'"
fi
png="$scratch/work/x.png"
if run_lightlab render builtin:slides-point-lighted-cube -o x.png >"$scratch/render.log" 2>&1; then
  kind="$(file -b "$png" 2>/dev/null || true)"
  if [[ "$kind" == "PNG image data, 1280 x 720,"* ]] && grep -a -q 'lightlab:scene' "$png"; then
    pass "headless render: x.png, $kind, with its scene"
  else
    fail "render wrote '${kind:-nothing}', expected a 1280 x 720 PNG carrying lightlab:scene"
  fi
else
  fail "render failed: $(cat "$scratch/render.log")"
fi

# --- Desktop entry
desktop="$pkgroot/usr/share/applications/lightlab.desktop"
if report="$(desktop-file-validate "$desktop" 2>&1)" && [ -z "$report" ]; then
  pass "desktop-file-validate: no errors, warnings or hints"
else
  fail "desktop-file-validate: $report"
fi
grep -qx 'Icon=lightlab' "$desktop" || fail "the desktop entry does not name the icon 'lightlab'"
grep -qx 'MimeType=application/x-lightlab-scene;' "$desktop" || fail "the desktop entry does not claim the scene type"

# --- Man page: no warnings from groff or man, and it documents the subcommand
man_page="$pkgroot/usr/share/man/man1/lightlab.1.gz"
if report="$(zcat "$man_page" | groff -man -Tutf8 -ww -z 2>&1)" && [ -z "$report" ]; then
  pass "groff -man -ww: no warnings"
else
  fail "groff: $report"
fi
if MANWIDTH=80 man --warnings -l "$man_page" >"$scratch/man.txt" 2>"$scratch/man.err" && [ ! -s "$scratch/man.err" ] &&
  grep -q 'lightlab render' "$scratch/man.txt" && grep -q "LightLab $version" "$scratch/man.txt"; then
  pass "man -l: $(wc -l <"$scratch/man.txt") lines, version $version"
else
  fail "man -l: $(cat "$scratch/man.err")"
fi

# Every built-in scene the binary knows (its error for an unknown one names
# them all) is listed in the man page, one tag line each.
ids="$({ run_lightlab render builtin:no-such-scene -o x.png 2>&1 || true; } |
  sed -n 's/.*(expected one of: \(.*\))$/\1/p')"
if [ -z "$ids" ]; then
  fail "lightlab render builtin:no-such-scene did not list the built-in scenes (expected one of: ...)"
fi
for id in ${ids//,/ }; do
  grep -qxE "[[:space:]]+$id" "$scratch/man.txt" || fail "the man page does not list the built-in scene $id"
done
pass "man page lists the built-in scenes: ${ids//, / }"

# --- MIME type: compile a database from the shared-mime-info base and ours
# (in a data folder of its own, named as the search path so that
# update-mime-database has nothing to warn about but our file; without an
# fsync per file, which costs seconds and protects nothing in a scratch folder).
mimedb="$scratch/share/mime"
mkdir -p "$mimedb/packages"
cp /usr/share/mime/packages/freedesktop.org.xml "$pkgroot/usr/share/mime/packages/lightlab.xml" "$mimedb/packages/"
if report="$(PKGSYSTEM_ENABLE_FSYNC=0 XDG_DATA_HOME="$scratch/share" XDG_DATA_DIRS="$scratch/share" \
  update-mime-database "$mimedb" 2>&1)" &&
  [ -z "$report" ] &&
  grep -qx '[0-9]*:application/x-lightlab-scene:\*\.lightlab\.json' "$mimedb/globs2" &&
  grep -qx 'application/x-lightlab-scene application/json' "$mimedb/subclasses"; then
  pass "MIME: application/x-lightlab-scene for *.lightlab.json, a kind of application/json"
else
  fail "MIME database: ${report:-the type, glob or subclass is missing}"
fi

# --- Icons: each PNG is the size its folder names
for size in 16 22 24 32 48 64 128 256; do
  icon="$pkgroot/usr/share/icons/hicolor/${size}x${size}/apps/lightlab.png"
  [[ "$(file -b "$icon" 2>/dev/null)" == "PNG image data, $size x $size,"* ]] || fail "icon ${size}x${size}: $(file -b "$icon" 2>&1)"
done
pass "icons: scalable and 8 PNG sizes"

if [ "$failures" -ne 0 ]; then
  echo "package_test: $failures check(s) failed for $deb" >&2
  exit 1
fi
echo "package_test: all checks passed for $deb"

#!/usr/bin/env bash
# Fetches the third-party C/C++ sources the browser build compiles with emcc
# (Dear ImGui, zlib, libpng, meshoptimizer) from Debian's archive, pinned by sha256, and
# unpacks them into DEST:
#
#   DEST/imgui/    imgui 1.86+ds      (Debian source package imgui 1.86+ds-1)
#   DEST/zlib/     zlib 1.2.13.dfsg   (Debian source package zlib 1:1.2.13.dfsg-1)
#   DEST/libpng/   libpng 1.6.39 with Debian's patches from 1.6.39-2+deb12u1
#   DEST/meshoptimizer/  meshoptimizer 0.18 with Debian's patches from 0.18+dfsg-2
#   DEST/downloads/  the verified tarballs, kept so a rerun downloads nothing
#
# Usage: scripts/fetch-web-sources.sh DEST
#
# Why from the pool and not `apt-get source`: that needs deb-src entries in
# the system's apt configuration, which this script must not change; the pool
# is plain HTTP and the pinned sha256 (copied from each package's .dsc) is
# what makes the download trustworthy, not the transport.
#
# Idempotent: a package whose folder carries a stamp naming exactly the pinned
# tarballs is skipped. Each package is unpacked and patched in a temporary
# folder inside DEST and renamed into place only when complete, so an
# interrupted or failed run never leaves a half-unpacked folder that a later
# run (or CMake) would take for a good one.
#
# Environment:
#   LIGHTLAB_DEBIAN_MIRROR  base URL of a Debian archive (default below). When
#     Debian drops a version from the pool (a point release supersedes
#     deb12u1, say), point it at a snapshot, e.g.
#     http://snapshot.debian.org/archive/debian/20251215T000000Z
#     The sha256 pins stay the same, so any mirror is as good as another.
set -euo pipefail

DEBIAN_MIRROR="${LIGHTLAB_DEBIAN_MIRROR:-http://deb.debian.org/debian}"

# Each file: its pool path and its sha256, copied from the .dsc named above it.
#   imgui_1.86+ds-1.dsc
IMGUI_ORIG="pool/main/i/imgui/imgui_1.86+ds.orig.tar.xz"
IMGUI_ORIG_SHA256="0dace0e8e57d298eb6e93af12dc19420cb96330832f6495c733b90aeeef11f64"
#   zlib_1.2.13.dfsg-1.dsc
ZLIB_ORIG="pool/main/z/zlib/zlib_1.2.13.dfsg.orig.tar.bz2"
ZLIB_ORIG_SHA256="71feb7947e3c00ef125f83b79a4e529bde31171e5babe48b391f06758d1ab0a1"
#   libpng1.6_1.6.39-2+deb12u1.dsc: the upstream tarball and Debian's packaging,
#   whose debian/patches holds the security fixes (CVE-2025-64505, -64506,
#   -64720, -65018, -66293) that Debian 12's libpng16-16 ships with.
LIBPNG_ORIG="pool/main/libp/libpng1.6/libpng1.6_1.6.39.orig.tar.gz"
LIBPNG_ORIG_SHA256="a00e9d2f2f664186e4202db9299397f851aea71b36a35e74910b8820e380d441"
LIBPNG_DEBIAN="pool/main/libp/libpng1.6/libpng1.6_1.6.39-2+deb12u1.debian.tar.xz"
LIBPNG_DEBIAN_SHA256="a73d8896e915e623873902ec2f1f51d0aa4c93d8f51c11f56a627cd79336c9ba"
#   meshoptimizer_0.18+dfsg-2.dsc: the library desktop builds link as Debian's
#   libmeshoptimizer2d (simplified copies of large meshes, app/assets).
MESHOPT_ORIG="pool/main/m/meshoptimizer/meshoptimizer_0.18+dfsg.orig.tar.xz"
MESHOPT_ORIG_SHA256="881ea2cc687f1fef5ce70484e0ca6504e13856dd856677749f3763bc685956d3"
MESHOPT_DEBIAN="pool/main/m/meshoptimizer/meshoptimizer_0.18+dfsg-2.debian.tar.xz"
MESHOPT_DEBIAN_SHA256="86df88697bd52d2aa980d0aa7c0c0d38af0dc4e150c6dca06ddc4a290d9bc29d"

die() {
  echo "fetch-web-sources: $*" >&2
  exit 1
}

[ $# -eq 1 ] || die "usage: $0 DEST   (DEST: the folder to unpack the sources into, e.g. build-web/sources)"
for tool in curl sha256sum tar xz bzip2 gzip patch flock; do
  command -v "$tool" >/dev/null 2>&1 ||
    die "'$tool' is missing; install it (scripts/install-web-deps.sh does) and rerun"
done

mkdir -p "$1"
DEST="$(cd "$1" && pwd)"
DOWNLOADS="$DEST/downloads"
mkdir -p "$DOWNLOADS"

# Two builds fetching into the same DEST at once would rename over each other.
exec 9>"$DEST/.fetch.lock"
flock 9
# Leftovers of a run that was killed outright (no EXIT trap ran): partial
# downloads and half-unpacked folders, all named with a leading dot.
rm -rf "$DOWNLOADS"/.*.part.* "$DEST"/.imgui.* "$DEST"/.zlib.* "$DEST"/.libpng.* "$DEST"/.meshoptimizer.*

# Temporary files and folders of this run, removed however it ends.
cleanup_paths=()
cleanup() {
  if [ ${#cleanup_paths[@]} -gt 0 ]; then rm -rf "${cleanup_paths[@]}"; fi
}
trap cleanup EXIT

sha256_of() { sha256sum "$1" | cut -d' ' -f1; }

# fetch POOL_PATH SHA256: leaves a verified copy in $DOWNLOADS and sets
# FETCHED to its path (a variable, not stdout: in a $(...) subshell the
# cleanup list and the EXIT trap would not cover the partial download).
fetch() {
  local pool_path="$1" want="$2"
  local name url file part got rc
  name="$(basename "$pool_path")"
  url="$DEBIAN_MIRROR/$pool_path"
  file="$DOWNLOADS/$name"
  if [ -f "$file" ]; then
    if [ "$(sha256_of "$file")" = "$want" ]; then
      FETCHED="$file"
      return
    fi
    # A cached copy that does not match (truncated by hand, a different
    # file of the same name) is not trusted: download it again.
    echo "fetch-web-sources: cached $name does not match its pinned sha256; downloading it again" >&2
    rm -f "$file"
  fi
  part="$(mktemp "$DOWNLOADS/.$name.part.XXXXXX")"
  cleanup_paths+=("$part")
  echo "fetch-web-sources: downloading $url" >&2
  rc=0
  curl --fail --location --silent --show-error --retry 3 --retry-delay 2 \
    --connect-timeout 30 --output "$part" "$url" || rc=$?
  if [ "$rc" -ne 0 ]; then
    die "downloading $url failed (curl exit code $rc).
  Check that the machine reaches $DEBIAN_MIRROR (try: curl -I $url),
  or set LIGHTLAB_DEBIAN_MIRROR to another Debian mirror or a snapshot.debian.org
  archive that still holds this version, then rerun: $0 $DEST"
  fi
  got="$(sha256_of "$part")"
  if [ "$got" != "$want" ]; then
    die "$name from $url does not match its pinned sha256.
  expected $want
  got      $got
  It was removed and nothing of it unpacked. If the mirror serves a damaged or different file, retry
  later or with another LIGHTLAB_DEBIAN_MIRROR; do not change the pin without
  checking it against the package's .dsc (listed in $0)."
  fi
  chmod 644 "$part" # mktemp made it private; it is a public tarball
  mv "$part" "$file"
  FETCHED="$file"
}

# install_package NAME STAMP UNPACK_FUNCTION: skips NAME when DEST/NAME carries
# STAMP, else runs UNPACK_FUNCTION TMPDIR (which must leave the sources in
# TMPDIR/src) and renames the result into place.
install_package() {
  local name="$1" stamp="$2" unpack="$3"
  local target="$DEST/$name" work
  if [ -f "$target/.lightlab-sources" ] && [ "$(cat "$target/.lightlab-sources")" = "$stamp" ]; then
    echo "fetch-web-sources: $name is up to date ($target)" >&2
    return
  fi
  work="$(mktemp -d "$DEST/.$name.XXXXXX")"
  cleanup_paths+=("$work")
  "$unpack" "$work"
  printf '%s\n' "$stamp" >"$work/src/.lightlab-sources"
  # Only now, with the new tree complete, does the old one go.
  rm -rf "$target"
  mv "$work/src" "$target"
  echo "fetch-web-sources: $name unpacked into $target" >&2
}

# unpack_single TARBALL TOPDIR WORK: the tarball's one top folder becomes WORK/src.
unpack_single() {
  local tarball="$1" topdir="$2" work="$3"
  # --no-same-owner: as root, tar would otherwise keep the uploader's uid.
  tar --no-same-owner -xf "$tarball" -C "$work"
  [ -d "$work/$topdir" ] || die "$(basename "$tarball") has no folder $topdir/ at its top"
  mv "$work/$topdir" "$work/src"
}

unpack_imgui() {
  fetch "$IMGUI_ORIG" "$IMGUI_ORIG_SHA256"
  unpack_single "$FETCHED" imgui-1.86 "$1"
}

unpack_zlib() {
  fetch "$ZLIB_ORIG" "$ZLIB_ORIG_SHA256"
  unpack_single "$FETCHED" zlib-1.2.13.dfsg "$1"
}

# apply_debian_series SRC DEBIAN_TARBALL WHAT: unpacks Debian's packaging into
# SRC and applies its debian/patches/series, in order, as dpkg-source would
# (quilt, -p1); lines starting with # are patches Debian itself leaves out.
apply_debian_series() {
  local src="$1" debian="$2" what="$3" series patch_name
  tar --no-same-owner -xf "$debian" -C "$src"
  series="$src/debian/patches/series"
  [ -f "$series" ] || die "$(basename "$debian") has no debian/patches/series"
  while read -r patch_name _; do
    case "$patch_name" in '' | '#'*) continue ;; esac
    patch --batch --forward --silent -p1 -d "$src" <"$src/debian/patches/$patch_name" ||
      die "Debian's patch $patch_name does not apply to $what"
  done <"$series"
}

unpack_libpng() {
  local orig
  fetch "$LIBPNG_ORIG" "$LIBPNG_ORIG_SHA256"
  orig="$FETCHED"
  fetch "$LIBPNG_DEBIAN" "$LIBPNG_DEBIAN_SHA256"
  unpack_single "$orig" libpng-1.6.39 "$1"
  apply_debian_series "$1/src" "$FETCHED" "libpng 1.6.39"
}

unpack_meshoptimizer() {
  local orig
  fetch "$MESHOPT_ORIG" "$MESHOPT_ORIG_SHA256"
  orig="$FETCHED"
  fetch "$MESHOPT_DEBIAN" "$MESHOPT_DEBIAN_SHA256"
  unpack_single "$orig" meshoptimizer-0.18 "$1"
  apply_debian_series "$1/src" "$FETCHED" "meshoptimizer 0.18"
}

install_package imgui "imgui $IMGUI_ORIG_SHA256" unpack_imgui
install_package zlib "zlib $ZLIB_ORIG_SHA256" unpack_zlib
install_package libpng "libpng $LIBPNG_ORIG_SHA256 $LIBPNG_DEBIAN_SHA256" unpack_libpng
install_package meshoptimizer "meshoptimizer $MESHOPT_ORIG_SHA256 $MESHOPT_DEBIAN_SHA256" unpack_meshoptimizer
echo "fetch-web-sources: sources ready in $DEST" >&2

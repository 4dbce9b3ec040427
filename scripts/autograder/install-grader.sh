#!/usr/bin/env bash
# Installs the packages LightLab's grader builds with (apt-get) and builds
# `lightlab` with -DLIGHTLAB_GRADER_ONLY=ON (core, the headless renderer and
# EGL on Mesa's llvmpipe; no GLFW, ImGui or FFmpeg) into PREFIX/bin.
# Run as root by Gradescope's setup.sh and the PrairieLearn image's Dockerfile.
#   install-grader.sh SOURCE_DIR [PREFIX]     # PREFIX: /usr/local by default
# LIGHTLAB_SKIP_APT=1 skips apt-get (the packages are there already).
# LIGHTLAB_GRADER_BUILD_TYPE: CMake's build type, Release by default. CI
# builds Debug (-O0, no debug info): it checks that this configuration
# builds, links no viewer library and grades, in a third of Release's time.
#
# Debian 12 and Ubuntu 22.04 (Gradescope's base image) have every package
# below under the same name; Ubuntu keeps libtinygltf-dev, libmeshoptimizer-dev,
# libcli11-dev and libstb-dev in universe (on in the ubuntu:22.04 image).
# Checked on Debian 12 with apt-cache; for 22.04 against packages.ubuntu.com's
# jammy pages (names and file lists: TinyGLTFConfig.cmake, meshoptimizerConfig.cmake),
# not on a jammy machine. What differs is versions, not names:
#   cmake 3.22.1 on jammy (3.25.1 here): the grader alone keeps to 3.22
#     (the top CMakeLists.txt), so nothing comes from outside apt;
#   g++ 11 on jammy (12 here): Debian 12's g++-11 stands in for it (README, Autograders);
#   meshoptimizer 0.17 on jammy (0.18 here): app/assets handles both;
#   tinygltf 2.5.0 on jammy (2.7.0 here); Mesa 22.0 on jammy (newer in
#     jammy-updates; 22.3 here).
set -euo pipefail
src="$(cd "${1:?usage: install-grader.sh SOURCE_DIR [PREFIX]}" && pwd)"
prefix="${2:-/usr/local}"
build="${LIGHTLAB_GRADER_BUILD_DIR:-$src/build-grader}"

packages=(
  build-essential cmake ninja-build pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev libpng-dev
  libtinygltf-dev libmeshoptimizer-dev libstb-dev
  libepoxy-dev libegl-dev
  # Mesa's EGL and its software rasteriser, llvmpipe (no GPU on the platforms)
  libegl-mesa0 libgl1-mesa-dri
)
if [ "${LIGHTLAB_SKIP_APT:-0}" != 1 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${packages[@]}"
fi

build_type="${LIGHTLAB_GRADER_BUILD_TYPE:-Release}"
debug_flags=()
[ "$build_type" = Debug ] && debug_flags=(-DCMAKE_CXX_FLAGS_DEBUG=-O0)
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${debug_flags[@]}" -DLIGHTLAB_GRADER_ONLY=ON \
  -DLIGHTLAB_BUILD_TESTS=OFF
cmake --build "$build" -j"$(nproc)"
cmake --install "$build" --prefix "$prefix"
"$prefix/bin/lightlab" --version

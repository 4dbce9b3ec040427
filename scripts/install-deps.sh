#!/usr/bin/env bash
# Installs the Debian 12 packages LightLab builds and tests with.
# Idempotent: when everything is present it only runs dpkg-query and exits.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libglfw3-dev libglm-dev libimgui-dev libtinygltf-dev libstb-dev
  nlohmann-json3-dev libepoxy-dev libegl-dev libgl-dev libgles-dev libcli11-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0 mesa-utils-bin
  xvfb xauth xdotool x11-utils imagemagick fonts-dejavu-core
  glslang-tools
  # simplified copies of large meshes, drawn while the view moves (app/assets/mesh_simplification)
  libmeshoptimizer-dev
  # animated exports (app/video/): Debian 12's FFmpeg 5.1 libraries
  libavcodec-dev libavformat-dev libavfilter-dev libswscale-dev libavutil-dev
  clang clang-tidy clang-format libclang-rt-14-dev
  # the .deb (scripts/package.sh) and its checks (tests/packaging)
  dpkg-dev file librsvg2-bin desktop-file-utils shared-mime-info man-db groff-base
  # the ready-made autograders (scripts/package-autograder.sh) and their tests (tests/autograder)
  zip
  # the translations' template and catalogs (scripts/update-translations.sh and its python3 extractor of
  # the built-ins' texts, tests/translations), and the font for Chinese, found through fontconfig
  # (app/ui/font_lookup): 56 MB to download
  gettext python3 fonts-noto-cjk libfontconfig-dev
)

bash "$(dirname "${BASH_SOURCE[0]}")/apt-install-missing.sh" install-deps "${packages[@]}"

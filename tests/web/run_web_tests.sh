#!/usr/bin/env bash
# The browser tests (tests/web/web_test.mjs) with what they need built:
#   1. the site and the single file (scripts/build-web.sh, into build-web/);
#   2. the broken-shader variant of the site (build-web/site-variant/: only the
#      embedded shaders and the link are redone; test c must see it fail);
#   3. the desktop tools in build/ (lightlab, lightlab_cpu_reference_render):
#      configured by scripts/build.sh, which CI runs before this;
#   4. npm ci in tests/web when node_modules is missing (puppeteer-core, pinned);
#   5. node --test (web_test.mjs: the page against core's CPU reference;
#      exercise_test.mjs: the shader exercises, their verdicts against
#      `lightlab grade --json`; export_webgl_test.mjs: the pages
#      `lightlab export-webgl` writes, against the same reference, and HTML
#      Tidy; export_starter_test.mjs: its assignment starters' checks against
#      `lightlab grade --json`; viewer_webgl_export_test.mjs: the page's File ▸
#      Export as WebGL page and Teach ▸ Show code; page_language_test.mjs: the
#      page's own words in the catalogs' languages, Chinese glyphs, the site's
#      size); exits non-zero on any failure.
# Prints how long each step took.
#
#   bash tests/web/run_web_tests.sh [node --test arguments, e.g. --test-name-pattern=idle]
#
# Environment: LIGHTLAB_DESKTOP_BUILD (default build), CHROMIUM (default /usr/bin/chromium).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
desktop="${LIGHTLAB_DESKTOP_BUILD:-build}"

timed() {
  local name="$1"
  shift
  local start=$SECONDS
  echo "--- $name"
  "$@"
  echo "--- $name: $((SECONDS - start)) s"
}

timed "web build (scripts/build-web.sh)" bash scripts/build-web.sh
timed "broken-shader variant (build-web/site-variant/)" bash tests/web/build_broken_variant.sh

desktop_tools() {
  if [ ! -f "$desktop/build.ninja" ]; then
    bash scripts/build.sh
  fi
  cmake --build "$desktop" --target lightlab lightlab_cpu_reference_render
}
timed "desktop tools ($desktop/)" desktop_tools

npm_deps() {
  if [ -d tests/web/node_modules/puppeteer-core ] && [ -d tests/web/node_modules/axe-core ]; then
    echo "tests/web/node_modules is there"
  else
    (cd tests/web && npm ci --no-audit --no-fund)
  fi
}
timed "npm ci (tests/web)" npm_deps

export LIGHTLAB_DESKTOP_BUILD="$root/$desktop"
export LIGHTLAB_WEB_BROKEN_SITE="$root/build-web/site-variant"
timed "node --test tests/web/web_test.mjs tests/web/accessibility_test.mjs tests/web/exercise_test.mjs tests/web/export_webgl_test.mjs tests/web/export_starter_test.mjs tests/web/viewer_webgl_export_test.mjs tests/web/page_language_test.mjs" \
  node --test --test-concurrency=1 --test-reporter=spec "$@" tests/web/web_test.mjs tests/web/accessibility_test.mjs \
  tests/web/exercise_test.mjs tests/web/export_webgl_test.mjs tests/web/export_starter_test.mjs \
  tests/web/viewer_webgl_export_test.mjs tests/web/page_language_test.mjs

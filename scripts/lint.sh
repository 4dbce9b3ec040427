#!/usr/bin/env bash
# Lints LightLab's own code, as CI does; exits non-zero on any finding.
#   1. clang-format --dry-run --Werror on every tracked *.cpp / *.hpp outside
#      third_party/ (style: .clang-format).
#   2. clang-tidy 14 on every tracked .cpp of core/, app/, bench/ and fuzz/
#      (checks: .clang-tidy; headers are checked through the sources that
#      include them, by its HeaderFilterRegex); tests/ too with
#      LIGHTLAB_LINT_TESTS=1. CI leaves tests/ out: its 53 files, each
#      parsing GoogleTest, were over half of lint's 9 minutes on 2 cores.
# Usage: scripts/lint.sh [BUILD_DIR]
#   With no argument it configures build-lint/ with clang and every part on
#   (tests, benchmarks, fuzz targets) for its compile database only; nothing
#   is built. With BUILD_DIR it uses that tree's compile_commands.json and
#   skips, with a note, the sources that tree does not build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ $# -eq 0 ]]; then
  CC=clang CXX=clang++ cmake -S . -B build-lint -G Ninja -DLIGHTLAB_BUILD_TESTS=ON -DLIGHTLAB_BUILD_BENCHMARKS=ON \
    -DLIGHTLAB_BUILD_FUZZERS=ON -DLIGHTLAB_UNITY_TESTS=OFF >/dev/null
  set -- build-lint
fi
build="$(cd "$1" 2>/dev/null && pwd)" || {
  echo "lint: build folder '$1' does not exist; run scripts/build.sh first" >&2
  exit 2
}
db="$build/compile_commands.json"
if [[ ! -f "$db" ]]; then
  echo "lint: $db not found; configure the build with CMake first (scripts/build.sh)" >&2
  exit 2
fi

pick() {  # the first of the given tools that is installed
  for tool in "$@"; do
    if command -v "$tool" >/dev/null; then
      echo "$tool"
      return
    fi
  done
  echo "lint: none of $* is installed (Debian: apt-get install clang-format clang-tidy)" >&2
  exit 2
}
format="$(pick clang-format-14 clang-format)"
tidy="$(pick clang-tidy-14 clang-tidy)"

start=$SECONDS
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# ---- clang-format ---------------------------------------------------------
git ls-files -z -- '*.cpp' '*.hpp' ':!:third_party/' >"$work/format-files"
format_count="$(tr -cd '\0' <"$work/format-files" | wc -c)"
format_status=0
xargs -0 -n 16 -P "$(nproc)" "$format" --dry-run --Werror <"$work/format-files" >"$work/format.log" 2>&1 ||
  format_status=1
format_findings="$(grep -c ': error: code should be clang-formatted' "$work/format.log" || true)"
if ((format_status != 0)); then
  cat "$work/format.log"
fi

# ---- clang-tidy -----------------------------------------------------------
# Absolute paths of the sources the compile database knows (one per line).
grep -o '"file": *"[^"]*"' "$db" | sed 's/^"file": *"//; s/"$//' | sort -u >"$work/known"
: >"$work/tidy-files"
skipped=()
while IFS= read -r file; do
  if grep -qxF "$root/$file" "$work/known"; then
    printf '%s\0' "$file" >>"$work/tidy-files"
  else
    skipped+=("$file")
  fi
done < <(git ls-files -- 'core/*.cpp' 'app/*.cpp' 'bench/*.cpp' 'fuzz/*.cpp' ${LIGHTLAB_LINT_TESTS:+'tests/*.cpp'})
tidy_count="$(tr -cd '\0' <"$work/tidy-files" | wc -c)"
for file in "${skipped[@]}"; do
  echo "lint: note: $file is not in $db (not built in this configuration); clang-tidy skipped it"
done

# One log per source, printed whole, so parallel runs do not interleave.
# GCC's flags in the database (-Wno-restrict, ...) are unknown to clang.
export tidy build work
xargs -0 -n 1 -P "$(nproc)" bash -c '
  log="$work/tidy.$(echo "$1" | tr / _).log"
  "$tidy" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option "$1" >"$log" 2>&1 || echo "$1" >>"$work/tidy-failed"
' _ <"$work/tidy-files"
tidy_status=0
if [[ -s "$work/tidy-failed" ]]; then
  tidy_status=1
  while IFS= read -r file; do
    # Drop clang-tidy's "N warnings generated." chatter; keep the findings.
    grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$' "$work/tidy.$(echo "$file" | tr / _).log" || true
  done < <(sort "$work/tidy-failed")
fi
# grep finds nothing on a clean run; that must not end the script (pipefail).
tidy_findings="$(cat "$work"/tidy.*.log 2>/dev/null | { grep -E '^[^ ].*:[0-9]+:[0-9]+: (warning|error): ' || true; } | sort -u | wc -l)"

# ---- summary --------------------------------------------------------------
echo
echo "lint: clang-format: $format_count files, $format_findings places need formatting"
echo "lint: clang-tidy: $tidy_count files, $tidy_findings findings, ${#skipped[@]} skipped (not in the compile database)"
echo "lint: $((SECONDS - start)) s"
if ((format_status != 0 || tidy_status != 0)); then
  echo "lint: FAILED"
  exit 1
fi
echo "lint: OK"

#!/usr/bin/env bash
# No English left outside the catalogs (issue 24): the string literals that
# app/ui and app/viewer hand straight to what draws or says text (Dear
# ImGui's Text, Button, Begin, ... and widgets::text, button, tooltip, ...,
# a notice's info or error), as xgettext finds them with those functions as
# its keywords. A literal that goes through tr() or trLabel() is not one of
# them: tr's result is not a literal. One with a word of three letters or
# more is English a user reads, unless it is listed, with why, in
# tests/translations/untranslated-allowed.txt (a formula, a window's hidden
# ID, a product's name).
#
#   bash scripts/check-untranslated.sh [ROOT]   exit 1, listing them, when there are any
#
# ROOT (default: the repository) is where app/ui and app/viewer are read; the
# allowed list is always the repository's.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root="${1:-$repo}"
found="$(mktemp --suffix=.pot)"
trap 'rm -f "$found"' EXIT
keywords=()
for k in Text TextUnformatted TextWrapped TextDisabled TextColored:2 BulletText Button SmallButton Checkbox \
         RadioButton Selectable MenuItem BeginMenu CollapsingHeader TreeNode SetTooltip Begin BeginPopupModal \
         text textDisabled textColored:2 announcement describeAsText button smallButton checkbox radio:2 \
         selectable section treeSection tooltip helpMarker menuItem beginMenu windowHeading combo slider \
         logSlider intSlider legibleSliderInt inputText info error warning; do
  keywords+=("--keyword=$k")
done
(cd "$root" && find app/ui app/viewer -name '*.cpp' | LC_ALL=C sort |
  xgettext --files-from=- --output="$found" --force-po --from-code=UTF-8 --language=C++ --keyword= \
    "${keywords[@]}" --add-location=file --sort-output)
python3 - "$found" "$repo/tests/translations/untranslated-allowed.txt" <<'PY'
import ast
import re
import sys

found, allowed_file = sys.argv[1], sys.argv[2]
allowed = set()
for line in open(allowed_file, encoding="utf-8"):
    if line.strip() and not line.startswith("#"):
        allowed.add(line.split("  #", 1)[0].rstrip("\n").rstrip())
entries, msgid, refs = [], None, []
for line in open(found, encoding="utf-8"):
    if line.startswith("#:"):
        refs = line[2:].split()
    elif line.startswith("msgid "):
        msgid = ast.literal_eval(line[6:])  # a C string as xgettext writes it: Python reads its escapes
    elif line.startswith('"') and msgid is not None:
        msgid += ast.literal_eval(line)
    elif line.startswith("msgstr") and msgid is not None:
        entries.append((msgid, refs))
        msgid, refs = None, []
left = [(m, r) for m, r in entries
        if m and not m.startswith("##") and re.search(r"[A-Za-z]{3,}", m.split("##")[0]) and m not in allowed]
for m, r in left:
    print(f"{' '.join(r)}: {m!r} is shown or said without tr()", file=sys.stderr)
if left:
    print(f"check-untranslated: {len(left)} English literal(s) outside the catalogs "
          "(wrap them in tr()/trLabel(), or list them in tests/translations/untranslated-allowed.txt with why)",
          file=sys.stderr)
    sys.exit(1)
print(f"check-untranslated: every literal the panels show goes through the catalogs "
      f"({len(entries)} literals read, {len(allowed)} allowed)")
PY

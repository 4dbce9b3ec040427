#!/usr/bin/env bash
# The translations' template and catalogs (issue 24), with Debian's gettext:
#
#   bash scripts/update-translations.sh          extract po/lightlab.pot from the
#                                                sources and merge it into po/*.po
#   bash scripts/update-translations.sh --check  exit 1 when po/lightlab.pot is not
#                                                what the sources give (CTest runs this)
#
# A message is what the sources pass to tr("..."), trc("context", "..."),
# trn("one", "many", n), trNoop("...") or trLabel("...") (core's
# lightlab/translation.hpp, app/ui/translated_label.hpp), what the web
# page's script passes to lightlabTr("...") or lightlabTrNoop("...")
# (app/web/page.js), and each text of
# the built-in lessons, challenges and exercises (their JSON's titles, notes,
# tasks, hints...: scripts/extract-builtin-texts.py). References carry
# the file, not the line, so moving code does not change the template.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

sources() {
  find app core -name '*.cpp' -o -name '*.hpp' | LC_ALL=C sort
}

extract() {  # extract OUTPUT
  sources | xgettext --files-from=- --output="$1" --from-code=UTF-8 --language=C++ \
    --keyword= --keyword=tr --keyword=trc:1c,2 --keyword=trn:1,2 --keyword=trNoop --keyword=trLabel \
    --add-comments=TRANSLATORS: --add-location=file --sort-output \
    --package-name=LightLab --msgid-bugs-address=https://github.com/lightlab/lightlab/issues \
    --copyright-holder="the LightLab developers"
  # xgettext writes "CHARSET" into a fresh template's header: UTF-8 is what it holds.
  sed -i 's/charset=CHARSET/charset=UTF-8/' "$1"
  # The web page's own words (app/web/page.js: lightlabTr("..."), lightlabTrNoop("...")).
  local page
  page="$(mktemp --suffix=.pot)"
  xgettext --output="$page" --from-code=UTF-8 --language=JavaScript \
    --keyword= --keyword=lightlabTr --keyword=lightlabTrNoop \
    --add-comments=TRANSLATORS: --add-location=file app/web/page.js
  sed -i 's/charset=CHARSET/charset=UTF-8/' "$page"
  msgcat --use-first --add-location=file --sort-output --output-file="$1" "$1" "$page"
  rm -f "$page"
  # The built-in lessons', challenges' and exercises' texts, which are JSON
  # inside raw strings where xgettext sees no message (scripts/extract-builtin-texts.py).
  local builtins
  builtins="$(mktemp --suffix=.po)"
  python3 scripts/extract-builtin-texts.py "$builtins"
  msgcat --use-first --add-location=file --sort-output --output-file="$1" "$1" "$builtins"
  rm -f "$builtins"
}

# The template without its creation date, which changes on every run.
undated() { grep -v '^"POT-Creation-Date:' "$1"; }

if [[ "${1:-}" == "--check" ]]; then
  fresh="$(mktemp --suffix=.pot)"
  trap 'rm -f "$fresh"' EXIT
  extract "$fresh"
  if ! diff -u <(undated po/lightlab.pot) <(undated "$fresh"); then
    echo "po/lightlab.pot is not what the sources give: run bash scripts/update-translations.sh" >&2
    exit 1
  fi
  for po in po/*.po; do
    msgfmt --check --output-file=/dev/null "$po"
  done
  echo "po/lightlab.pot is current; $(ls po/*.po | wc -l) catalogs check"
  exit 0
fi

extract po/lightlab.pot
for po in po/*.po; do
  [[ -e "$po" ]] || continue
  msgmerge --quiet --update --backup=none --add-location=file --sort-output "$po" po/lightlab.pot
done
echo "po/lightlab.pot: $(grep -c '^msgid ' po/lightlab.pot) messages (the header among them)"

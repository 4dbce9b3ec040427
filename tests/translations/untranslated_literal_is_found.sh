#!/usr/bin/env bash
# scripts/check-untranslated.sh can fail: on a scratch tree whose one panel
# shows "Brand new words" without tr() (beside one that goes through tr), it
# exits 1 naming that literal and its file, and not the translated one.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/app/ui" "$scratch/app/viewer"
cat >"$scratch/app/ui/new_panel.cpp" <<'CPP'
void newPanel() {
  widgets::text("Brand new words");
  widgets::text(tr("Words through the catalog"));
  ImGui::Begin("##hidden");
}
CPP
if said="$(bash "$repo/scripts/check-untranslated.sh" "$scratch" 2>&1)"; then
  echo "check-untranslated passed a panel with an untranslated literal:" >&2
  echo "$said" >&2
  exit 1
fi
grep -q "app/ui/new_panel.cpp: 'Brand new words'" <<<"$said" || { echo "$said" >&2; exit 1; }
if grep -q "Words through the catalog" <<<"$said"; then
  echo "a literal that goes through tr() was counted: $said" >&2
  exit 1
fi
echo "ok: the untranslated literal is found, the translated one is not"

#!/usr/bin/env bash
# Fails when the German translation is not complete: lupdate over the GUI's sources (widgets/ and
# app/gui/) into a copy of translations/soccer_vision_de.ts must find no new text, drop no entry
# and leave nothing unfinished. Run by ctest; to fix, run `cmake --build build --target
# sv_gui_lupdate` and translate what it marks unfinished (Qt Linguist, or by hand).
#   scripts/check_translations.sh [LUPDATE]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lupdate=${1:-$(command -v lupdate || echo /usr/lib/qt6/bin/lupdate)}
[ -x "$lupdate" ] || { echo "check_translations: lupdate not found (apt-get install qt6-tools-dev-tools)" >&2; exit 2; }
ts="$root/translations/soccer_vision_de.ts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$ts" "$work/de.ts"
mapfile -t sources < <(find "$root/widgets" "$root/app/gui" -name '*.cpp' -o -name '*.h' | sort)
"$lupdate" -silent -no-obsolete -locations none -I "$root" "${sources[@]}" -ts "$work/de.ts" >/dev/null 2>&1
status=0
if ! cmp -s "$ts" "$work/de.ts"; then
  echo "check_translations: $ts is not up to date with the sources (lupdate would change it):" >&2
  diff "$ts" "$work/de.ts" | head -20 >&2
  status=1
fi
unfinished=$(grep -c 'type="unfinished"' "$work/de.ts" || true)
if [ "$unfinished" != 0 ]; then
  echo "check_translations: $unfinished German translations unfinished:" >&2
  grep -B2 'type="unfinished"' "$work/de.ts" | grep '<source>' | head -20 >&2
  status=1
fi
messages=$(grep -c '<message' "$work/de.ts" || true)
[ "$status" = 0 ] && echo "check_translations: $messages texts, all translated"
exit "$status"

#!/usr/bin/env bash
# Regenerates the tables in docs/ that come from the code: scene keys (docs/SCENE.md) and series
# columns (docs/FORMATS.md), between "<!-- generated: CMD -->" and "<!-- end generated -->".
set -euo pipefail
cd "$(dirname "$0")/.."
rubble=build/rubble
[ -x "$rubble" ] || { echo "build first: scripts/build.sh" >&2; exit 1; }
regen() {  # file, command
  local file=$1 cmd=$2 tmp
  tmp=$(mktemp)
  $rubble $cmd > "$tmp.table"
  awk -v marker="<!-- generated: rubble $cmd -->" -v table="$tmp.table" '
    $0 == marker { print; while ((getline line < table) > 0) print line; skip = 1; next }
    /<!-- end generated -->/ { skip = 0 }
    !skip { print }' "$file" > "$tmp"
  mv "$tmp" "$file"
  rm -f "$tmp.table"
}
regen docs/SCENE.md "keys --markdown"
regen docs/FORMATS.md "columns"
echo "docs: regenerated SCENE.md and FORMATS.md tables"

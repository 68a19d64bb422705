#!/usr/bin/env bash
# Contact-force chains in the pile at rest after a few quakes: the run records every frame's
# contacts, and each contact is drawn as a segment as thick as its normal force (relative to
# the mean). About 10 s.
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-10}
run=${RUN:-runs/chains}
out=${OUT:-out/force_chains.png}

mkdir -p "$(dirname "$out")"
"$rubble" run assets/scenes/reference.toml --quakes "$quakes" --out "$run" --force --frames-contacts
"$rubble" snap "$run" --quakes "$quakes" --chains --out "$out"

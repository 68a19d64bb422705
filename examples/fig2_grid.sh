#!/usr/bin/env bash
# Paper Fig. 2: the reference aggregate (mu = 0.8, T_S = 1.25 s, J* = 1e4) as a 2 x 2 grid of
# snapshots, red small grains and blue large ones, panels (a)-(d).
#
# Short version (about a minute: 120 quakes at ~0.4 s each): quakes 0, 30, 60, 120.
# Full length, as in the paper (2000 quakes, ~15 min on one core):
#   QUAKES=2000 PANELS=0,500,1000,2000 examples/fig2_grid.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-120}
panels=${PANELS:-0,30,60,120}
run=${RUN:-runs/fig2}
out=${OUT:-out/fig2.png}

mkdir -p "$(dirname "$out")"
"$rubble" run assets/scenes/reference.toml --quakes "$quakes" --out "$run" --force
"$rubble" snap "$run" --quakes "$panels" --out "$out"

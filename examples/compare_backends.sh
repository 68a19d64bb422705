#!/usr/bin/env bash
# The same asteroid in the soft solver and in Box2D, from the same initial grains of every seed:
# a table with differences, Ψ of every backend and seed, and the first seed side by side as a
# picture and a movie.
#
# Short version (about two minutes): 2 seeds, 20 quakes. As in docs/BACKENDS.md:
#   SEEDS=3 QUAKES=100 examples/compare_backends.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-20}
seeds=${SEEDS:-2}
out=${OUT:-out/compare}

"$rubble" compare assets/scenes/reference.toml --backends soft,box2d --seeds "$seeds" \
  --quakes "$quakes" --out "$out" --force

#!/usr/bin/env bash
# Paper Fig. 12: a movie of the reference aggregate, one frame per quake, in which the large
# grains first move outwards and, after thousands of quakes, gather into lobes at the surface.
#
# Short version (about a minute): 120 quakes, a 4 s movie at 30 fps.
# Full length (5000 quakes, ~35 min on one core; every 5th quake, a 33 s movie):
#   QUAKES=5000 EVERY=5 examples/lobe_movie.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-120}
every=${EVERY:-1}
run=${RUN:-runs/lobes}
out=${OUT:-out/lobes.mp4}

mkdir -p "$(dirname "$out")"
"$rubble" run assets/scenes/reference.toml --quakes "$quakes" --out "$run" --force
"$rubble" movie "$run" --out "$out" --fps 30 --every "$every"

#!/usr/bin/env bash
# One quake in slow motion: a frame every 0.05 s through quake 3 of the reference scene (the
# field reverses for T_S = 1.25 s, the pile swells, then falls back and settles), with an
# orientation mark on every grain. About 20 s: 3 quakes, 250 frames, an 8 s movie at 30 fps.
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quake=${QUAKE:-3}
every=${FRAMES_EVERY:-0.05s}
run=${RUN:-runs/slow_quake}
out=${OUT:-out/slow_quake.mp4}

mkdir -p "$(dirname "$out")"
"$rubble" run assets/scenes/reference.toml --quakes "$quake" --out "$run" --force \
  --frames-quakes "$quake" --frames-every "$every"
"$rubble" movie "$run" --out "$out" --from "$quake" --to "$quake" --marks

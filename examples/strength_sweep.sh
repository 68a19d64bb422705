#!/usr/bin/env bash
# Paper Fig. 4: Ψ∞ and τ against the perturbation strength T_S √g, by friction coefficient μ.
#
# Short version (a few minutes): T_S = 1.0 and 1.5 s at μ = 0.5 and 0.8, 60 quakes each. The
# paper's sweep (T_S = 1 … 1.75 s, μ = 0.3, 0.5, 0.8, 2000 quakes):
#   TS="1.0 1.25 1.5 1.75" MUS="0.3 0.5 0.8" QUAKES=2000 examples/strength_sweep.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-60}
ts=${TS:-1.0 1.5}
mus=${MUS:-0.5 0.8}
run=${RUN:-runs/strength}
out=${OUT:-out/strength}

dirs=()
for t in $ts; do
  for mu in $mus; do
    "$rubble" run assets/scenes/reference.toml --quakes "$quakes" --set quake.duration="$t" \
      --set contact.mu="$mu" --set name="TS${t}_mu$mu" --out "$run/TS${t}_mu$mu" --force \
      --no-frames > /dev/null
    dirs+=("$run/TS${t}_mu$mu")
  done
done
"$rubble" report "${dirs[@]}" --out "$out"

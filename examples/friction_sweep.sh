#!/usr/bin/env bash
# Paper Figs. 5 and 8: mobility and the sliding fraction against the friction coefficient μ,
# with the fit α_S(μ) = 1 − μ/μ0, from one run per μ (T_S = 1.25 s, g = 1, J* = 1e4).
#
# Short version (about a minute): 3 values of μ, 40 quakes each. The paper's sweep:
#   MUS="0.1 0.2 0.3 0.5 0.8 1.0" QUAKES=500 examples/friction_sweep.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-40}
mus=${MUS:-0.2 0.5 0.8}
run=${RUN:-runs/friction}
out=${OUT:-out/friction}

dirs=()
for mu in $mus; do
  "$rubble" run assets/scenes/reference.toml --quakes "$quakes" --set contact.mu="$mu" \
    --set name="mu$mu" --out "$run/mu$mu" --force --no-frames > /dev/null
  dirs+=("$run/mu$mu")
done
"$rubble" report "${dirs[@]}" --out "$out"

#!/usr/bin/env bash
# Paper Fig. 3: Ψ against quakes for the reference case, the exponential fit and a semilog inset
# of Ψ∞ − Ψ. The fit's values are printed and stored in the run's summary.json.
#
# Short version (about a minute): 150 quakes. Full length (2000 quakes, ~15 min on one core):
#   QUAKES=2000 examples/psi_fit.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-150}
run=${RUN:-runs/psi}
out=${OUT:-out/psi.png}

mkdir -p "$(dirname "$out")"
"$rubble" run assets/scenes/reference.toml --quakes "$quakes" --out "$run" --force --no-frames
"$rubble" plot "$run" --out "$out"

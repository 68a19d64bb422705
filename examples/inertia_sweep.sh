#!/usr/bin/env bash
# Paper Figs. 9 and 10: segregation quality Ψ∞ and time τ against the reduced moment of inertia
# J* (μ = 0.5), with J* = ∞ (rotation frozen) as a reference line.
#
# Short version (a few minutes): J* = 1, 100 and ∞, 60 quakes each (fits need more quakes to
# converge; rubble report leaves out the ones that did not and says so). The paper's sweep:
#   JS="0.1 1 10 100 1000 10000 inf" QUAKES=2000 examples/inertia_sweep.sh
set -euo pipefail
rubble=${RUBBLE:-build/rubble}
quakes=${QUAKES:-60}
js=${JS:-1 100 inf}
run=${RUN:-runs/inertia}
out=${OUT:-out/inertia}

dirs=()
for j in $js; do
  "$rubble" run assets/scenes/reference.toml --quakes "$quakes" --set contact.mu=0.5 \
    --set grains.inertia_scale="$j" --set name="J$j" --out "$run/J$j" --force --no-frames > /dev/null
  dirs+=("$run/J$j")
done
"$rubble" report "${dirs[@]}" --out "$out"

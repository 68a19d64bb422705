#!/usr/bin/env bash
# rubble against LAMMPS on decks written by `rubble export-lammps`: for each case (μ, J*) and
# seed, the soft backend and LAMMPS run the same initial grains for QUAKES quakes; the table
# compares the segregation gain Ψ(q) − Ψ(0) (mean ± standard error over seeds, and z of the
# difference) at quakes 10, 25, 50 and QUAKES. Series are kept under OUT (small CSVs).
# Cost: ~1 min (rubble) + ~5 min (LAMMPS) per case and seed for 100 quakes on one core.
# Run: bench/lammps/validate.sh [OUT] (env SEEDS="1 2 3" QUAKES=100 CASES="0.8:inf 0.5:1")
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
out=${1:-bench/lammps/validation}
seeds=${SEEDS:-1 2 3}
quakes=${QUAKES:-100}
cases=${CASES:-0.8:inf 0.5:1}
rubble=${RUBBLE:-build/rubble}
scene=${SCENE:-assets/scenes/reference.toml}
mkdir -p "$out"
for c in $cases; do
  mu=${c%%:*}
  j=${c##*:}
  for seed in $seeds; do
    name="mu${mu}_J${j}_seed${seed}"
    sets=(--set contact.mu="$mu" --set grains.inertia_scale="$j" --set init.seed="$seed")
    if [ ! -s "$out/$name.rubble.csv" ]; then
      work=$(mktemp -d)
      start=$(date +%s.%N)
      "$rubble" run "$scene" "${sets[@]}" --quakes "$quakes" --no-frames --out "$work/run" > /dev/null
      end=$(date +%s.%N)
      cp "$work/run/series.csv" "$out/$name.rubble.csv"
      echo "$name rubble $(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.1f", b-a}') s" >> "$out/wall.txt"
      rm -rf "$work"
    fi
    if [ ! -s "$out/$name.lammps.csv" ]; then
      deck=$(mktemp -d)
      "$rubble" export-lammps "$scene" "${sets[@]}" --quakes "$quakes" --dump-every "$quakes" \
        --out "$deck" --force > /dev/null
      (cd "$deck" && OMP_NUM_THREADS=1 lmp -in in.rubble -log lammps.log -screen none)
      cp "$deck/series_lammps.csv" "$out/$name.lammps.csv"
      echo "$name lammps $(awk '/^Loop time of/ {print $4}' "$deck/lammps.log") s" >> "$out/wall.txt"
      rm -rf "$deck"
    fi
    echo "done $name"
  done
done
/usr/bin/python3 "$root/bench/lammps/gain_table.py" "$out" "$quakes" $cases -- $seeds | tee "$out/table.md"

#!/usr/bin/env bash
# rubble against Debian's LAMMPS on the same 1000 initial grains and the same contact law, one
# core each, one after the other in one run of this script: wall time for the initial collapse
# period (25 000 steps at dt = 5e-4 s). Installs lammps (Debian package) if missing.
# Run: bench/lammps/compare.sh [SCENE]   (default assets/scenes/reference.toml)
set -euo pipefail
cd "$(dirname "$0")/../.."
scene=${1:-assets/scenes/reference.toml}
if ! command -v lmp > /dev/null; then
  echo "installing Debian's lammps (bench only)"
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends lammps > /dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
eval "$(build/bench/export_lammps_data "$scene" "$work/grains.data" | awk '{print $1 "=" $2}')"
steps=25000
kn=1e4; gamma=30; mu=0.8
kt=$(awk -v k=$kn 'BEGIN{printf "%.17g", 2*k/7}')
(cd "$work" && OMP_NUM_THREADS=1 lmp -in "$OLDPWD/bench/lammps/in.rubble" -log lammps.log -screen none \
  -var data grains.data -var kn $kn -var gamma $gamma -var kt "$kt" -var mu $mu -var g "$g" \
  -var rast "$r_ast" -var period 12.5 -var duration 1.25 -var dt 5e-4 -var steps $steps)
lammps_wall=$(awk '/^Loop time of/ {print $4}' "$work/lammps.log")
lammps_pair=$(awk '/^Pair  *\|/ {print $3}' "$work/lammps.log")
build/rubble run "$scene" --quakes 0 --out "$work/rubble" > /dev/null
rubble_wall=$(awk -F': ' '/"wall_seconds"/ {gsub(",", "", $2); print $2}' "$work/rubble/summary.json")
awk -v l="$lammps_wall" -v p="$lammps_pair" -v r="$rubble_wall" -v n=$steps 'BEGIN {
  printf "| program | wall s for %d steps | µs per step | of which contact forces |\n|---|---|---|---|\n", n
  printf "| LAMMPS (Debian 20220106, pair granular, 1 core) | %.2f | %.1f | %.1f µs |\n", l, 1e6*l/n, 1e6*p/n
  printf "| rubble soft (1 core) | %.2f | %.1f | |\n", r, 1e6*r/n
  printf "\nrubble is %.1f× faster on this run.\n", l/r }'

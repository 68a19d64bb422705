#!/usr/bin/env bash
# `rubble export-lammps` writes a deck that stock LAMMPS (Debian's lmp) runs, on 1 and on 2 MPI
# ranks, and `rubble import` reads its output back: the deck's own series (fix print of LAMMPS
# computes) agrees with what rubble's observables compute from the dumped grains (Ψ, kinetic and
# rotational energy, for J* = 1 and J* = inf), snap pictures the imported run, and a J* that
# LAMMPS cannot express is refused with the reason. Fails, never skips, without lmp.
# Run: tests/exports/lammps_deck_test.sh RUBBLE WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../lib/prelude.sh" lammps_deck_test.sh "$@"
need lmp mpirun /usr/bin/python3

cp "$tests/scenes/small_pile.toml" small.toml

for j in 1 inf; do
  "$rubble" export-lammps small.toml --set grains.inertia_scale=$j --quakes 3 --out deck_$j > /dev/null
  (cd deck_$j && lmp -in in.rubble -log lammps.log -screen none) || fail "lmp on deck_$j (deck_$j/lammps.log)"
  "$rubble" import deck_$j --out run_$j > /dev/null
  # The same frames without the deck's series: rubble derives Ψ and the energies itself.
  "$rubble" import deck_$j/frames.dump --scene deck_$j/scene.toml --out derived_$j > /dev/null
  /usr/bin/python3 "$here/compare_series.py" run_$j/series.csv derived_$j/series.csv "$j" ||
    fail "J* = $j: the deck's series disagrees with rubble's observables"
done

# Two MPI ranks run the same deck (the dump is sorted by id; import checks the grain count).
# hwloc's GL component probes X displays :0, :1, … on its own; readers_test.sh's Xvfb (running
# beside this test under ctest -j) may be one and vanish mid-probe, killing mpirun ("X connection
# to :0 broken"). The topology needs no display.
export HWLOC_COMPONENTS=-gl
mkdir -p deck_np2
cp deck_1/in.rubble deck_1/grains.data deck_1/scene.toml deck_np2/
(cd deck_np2 && mpirun --allow-run-as-root --oversubscribe -np 2 lmp -in in.rubble -log lammps.log -screen none) ||
  fail "mpirun -np 2 lmp (deck_np2/lammps.log)"
grep -q '^  1 by 2 by 1 MPI processor grid\|^  2 by 1 by 1 MPI processor grid' deck_np2/lammps.log || fail "not 2 ranks"
"$rubble" import deck_np2 --out run_np2 > /dev/null
[ "$(wc -l < run_np2/series.csv)" -eq 5 ] || fail "2 ranks: series has $(wc -l < run_np2/series.csv) lines, expected 5"

if command -v "$(dirname "$rubble")/rubble" > /dev/null && "$rubble" snap --help > /dev/null 2>&1; then
  "$rubble" snap run_1 --quakes 0,3 --out lammps.png > /dev/null || fail "snap of the imported run"
  [ -s lammps.png ] || fail "snap wrote no picture"
fi

# Refusals: J* = 1e4 has no stock LAMMPS integrator; an existing deck is not overwritten.
if "$rubble" export-lammps small.toml --set grains.inertia_scale=1e4 --out refused 2> refused.txt; then
  fail "J* = 1e4 was exported"
fi
grep -q 'cannot be expressed in stock LAMMPS' refused.txt || fail "refusal says: $(cat refused.txt)"
[ ! -e refused ] || fail "a refused export left a directory"
if "$rubble" export-lammps small.toml --set grains.inertia_scale=1 --out deck_1 2> again.txt; then
  fail "an existing deck was replaced without --force"
fi
# A departure from the paper's law, or the field toward the centre of mass, would run in LAMMPS as
# the paper's law toward O: refused by name.
for set in departure.torque_damping=0.7 departure.slide_reset=true field.centre=com; do
  if "$rubble" export-lammps small.toml --set grains.inertia_scale=inf --set "$set" \
      --out "refused_${set%%=*}" 2> refused.txt; then
    fail "$set was exported"
  fi
  grep -q "${set%%=*}" refused.txt || fail "the refusal of $set says: $(cat refused.txt)"
  [ ! -e "refused_${set%%=*}" ] || fail "the refused export of $set left a directory"
done
echo "lammps deck: J* = 1 and inf run and import; 2 ranks run; refusals hold"

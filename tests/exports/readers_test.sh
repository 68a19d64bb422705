#!/usr/bin/env bash
# rubble's exports opened by the real readers: ASE (Debian's python3-ase) reads the extended XYZ
# and the LAMMPS dump (and `rubble import` reads both back to the run's Ψ), LAMMPS itself finds
# every dump frame by its true TIMESTEP (read_dump), and
# ParaView (pvpython, off-screen on an Xvfb display) opens the .vtp and .pvd and renders them. Fails,
# never skips, when a reader is missing (scripts/setup.sh installs them).
# Run: tests/exports/readers_test.sh RUBBLE WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../lib/prelude.sh" readers_test.sh "$@"
need /usr/bin/python3 lmp pvpython Xvfb

cp "$tests/scenes/small_pile.toml" small.toml
"$rubble" run small.toml --quakes 3 --out run > /dev/null
"$rubble" export run --out run.xyz
"$rubble" export run --from 1 --to 2 --out run.dump
"$rubble" export run --out run.pvd
"$rubble" export run --state --out state.vtp

/usr/bin/python3 "$here/read_with_ase.py" run.xyz run.dump 4000 5e-4

# rubble's own exports come back through `rubble import`: the series derived from the frames has
# the run's Ψ at every period end (to the trajectory's 16-bit positions) and its quakes.
"$rubble" import run.xyz --scene small.toml --out from_xyz > /dev/null
"$rubble" import run.dump --scene small.toml --out from_dump > /dev/null
/usr/bin/python3 - run/series.csv from_xyz/series.csv from_dump/series.csv << 'PY'
import csv, sys
ref = {r["quake"]: float(r["Psi"]) for r in csv.DictReader(open(sys.argv[1]))}
for path, quakes in ((sys.argv[2], ["0", "1", "2", "3"]), (sys.argv[3], ["1", "2"])):
    rows = list(csv.DictReader(open(path)))
    assert [r["quake"] for r in rows] == quakes, (path, [r["quake"] for r in rows])
    for r in rows:
        assert abs(float(r["Psi"]) - ref[r["quake"]]) < 2e-3, (path, r["quake"], r["Psi"], ref[r["quake"]])
print("import: Psi of the imported XYZ and dump frames matches the run's series")
PY

# LAMMPS's read_dump finds a frame by its TIMESTEP and sets the clock to it: quake 2's period end
# must be step 12000 (t = 6 s).
cat > in.read << 'LMP'
dimension 2
units si
atom_style sphere
boundary f f p
region box block -40 40 -40 40 -0.5 0.5
create_box 2 box
read_dump run.dump 12000 x y box no add keep
variable n equal count(all)
variable s equal step
print "read: ${n} atoms at step ${s}"
LMP
lmp -in in.read -log none -screen lammps.out > /dev/null || { cat lammps.out; echo "FAIL: lmp"; exit 1; }
grep -q '^read: 100 atoms at step 12000$' lammps.out || { cat lammps.out; echo "FAIL: read_dump"; exit 1; }
# A made-up step is not found: the TIMESTEP really is what read_dump matches on.
sed -i 's/^read_dump run.dump 12000/read_dump run.dump 2025000/' in.read
if lmp -in in.read -log none -screen lammps_bad.out > /dev/null 2>&1; then
  echo "FAIL: read_dump accepted a step the dump does not hold"; exit 1
fi
echo "lammps: read_dump found step 12000 with 100 atoms"

# Debian's ParaView renders through GLX only: an Xvfb of our own, which picks a free display and
# writes its number to fd 3 once it accepts connections (-displayfd), stopped by its pid.
# -noreset: by default an X server resets when its last client disconnects and refuses
# connections meanwhile, and ParaView opens and closes several (measured: 1 XOpenDisplay in 10
# failed without it, none in 600 with it).
Xvfb -displayfd 3 -noreset -screen 0 640x480x24 -nolisten tcp 3> xvfb.display 2> xvfb.log &
xvfb=$!
trap 'kill "$xvfb" 2> /dev/null || true' EXIT
for _ in $(seq 300); do
  [ -s xvfb.display ] && break
  sleep 0.1
done
display=$(tr -d '[:space:]' < xvfb.display)
[ -n "$display" ] || { cat xvfb.log; echo "FAIL: Xvfb did not start in 30 s"; exit 1; }
DISPLAY=":$display" pvpython --force-offscreen-rendering "$here/render_with_paraview.py" \
  state.vtp run.pvd paraview.png

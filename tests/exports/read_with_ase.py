"""Reads rubble's extended XYZ and LAMMPS dump with ASE (Debian's python3-ase) and checks what a
user of ASE gets: frames, species, positions, radii, size classes and the step of every frame.
Usage: read_with_ase.py RUN.xyz RUN.dump STEPS_PER_PERIOD DT
The dump holds the XYZ's frames 1 and 2 (quakes 1 and 2)."""
import sys

import ase.io
import numpy as np

xyz_path, dump_path, steps_per_period, dt = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


frames = ase.io.read(xyz_path, index=":", format="extxyz")
check(len(frames) == 4, f"xyz: {len(frames)} frames, expected 4 (quakes 0..3)")
for q, atoms in enumerate(frames):
    check(len(atoms) == 100, f"xyz frame {q}: {len(atoms)} atoms")
    symbols = atoms.get_chemical_symbols()
    check(symbols.count("He") == 20 and symbols.count("H") == 80,
          f"xyz frame {q}: {symbols.count('He')} He / {symbols.count('H')} H, expected 20 / 80")
    radius = atoms.arrays["radius"]
    size_class = atoms.arrays["size_class"]
    large = size_class == 2
    check(np.array_equal(large, np.array(symbols) == "He"), f"xyz frame {q}: size_class != species")
    check(np.all((radius[large] >= 0.8) & (radius[large] <= 1.2)), f"xyz frame {q}: large radii")
    check(np.all((radius[~large] >= 0.4) & (radius[~large] <= 0.6)), f"xyz frame {q}: small radii")
    check(np.all(atoms.positions[:, 2] == 0.0), f"xyz frame {q}: z != 0")
    # Period end of quake q is t = (q + 1) T: step (q + 1) × steps per period, t = step × dt.
    step = atoms.info["Step"]
    check(step == (q + 1) * steps_per_period, f"xyz frame {q}: Step={step}")
    check(abs(atoms.info["Time"] - step * dt) < 1e-9, f"xyz frame {q}: Time={atoms.info['Time']} != Step*dt")
    check(atoms.info["Quake"] == q, f"xyz frame {q}: Quake={atoms.info['Quake']}")

dump = ase.io.read(dump_path, index=":", format="lammps-dump-text")
check(len(dump) == 2, f"dump: {len(dump)} frames, expected 2 (quakes 1, 2)")
for k, atoms in enumerate(dump):
    ref = frames[k + 1]
    # ASE names dump type 1 H and type 2 He, the XYZ's species: the two files agree grain by grain.
    check(atoms.get_chemical_symbols() == ref.get_chemical_symbols(), f"dump frame {k}: species differ from xyz")
    err = np.max(np.abs(atoms.positions - ref.positions))
    check(err < 1e-6, f"dump frame {k}: positions differ from xyz by {err}")

print(f"ase {ase.__version__}: xyz {len(frames)} frames, dump {len(dump)} frames")
if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok")

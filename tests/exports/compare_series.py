"""The deck's fix print series (LAMMPS computes) against rubble's observables of the dumped frames.
Usage: compare_series.py DECK_SERIES.csv DERIVED_SERIES.csv JSTAR"""
import csv
import sys

deck_path, derived_path, jstar = sys.argv[1:4]
deck = list(csv.DictReader(open(deck_path)))
derived = list(csv.DictReader(open(derived_path)))
failures = []
if [r["quake"] for r in deck] != ["0", "1", "2", "3"]:
    failures.append(f"deck quakes {[r['quake'] for r in deck]}, expected 0..3")
if [r["quake"] for r in derived] != [r["quake"] for r in deck]:
    failures.append("derived and deck series have different quakes")
for a, b in zip(deck, derived):
    q = a["quake"]
    # Positions and velocities are dumped with 9 significant digits.
    for col, tol in (("time", 1e-12), ("psi", 1e-7), ("Psi", 1e-6)):
        if abs(float(a[col]) - float(b[col])) > tol:
            failures.append(f"quake {q}: {col} deck {a[col]} vs rubble {b[col]}")
    for col in ("kinetic", "rotational"):
        x, y = float(a[col]), float(b[col])
        if abs(x - y) > 1e-6 * max(1.0, abs(x)):
            failures.append(f"quake {q}: {col} deck {x} vs rubble {y}")
    if jstar == "inf" and float(a["rotational"]) != 0.0:
        failures.append(f"quake {q}: J* = inf but rotational = {a['rotational']}")
    if jstar == "1" and float(a["rotational"]) <= 0.0:
        failures.append(f"quake {q}: J* = 1 but no rotational energy")
    if int(a["contacts"]) <= 0:
        failures.append(f"quake {q}: no contacts")
if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"J* = {jstar}: {len(deck)} period ends agree (psi, Psi, kinetic, rotational)")

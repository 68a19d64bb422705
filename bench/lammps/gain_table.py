"""Table of the segregation gain Ψ(q) − Ψ(0), rubble against LAMMPS, from bench/lammps/validate.sh's
series. Usage: gain_table.py DIR QUAKES CASE... -- SEED...   (CASE = mu:J, files DIR/mu{mu}_J{J}_seed{s}.{rubble,lammps}.csv)"""
import csv
import math
import os
import sys

args = sys.argv[1:]
directory, last = args[0], int(args[1])
split = args.index("--")
cases, seeds = args[2:split], args[split + 1:]
marks = sorted({q for q in (10, 25, 50, last) if q <= last})


def gains(path):
    with open(path) as f:
        rows = {int(float(r["quake"])): float(r["Psi"]) for r in csv.DictReader(f) if float(r["quake"]) >= 0}
    return {q: rows[q] - rows[0] for q in marks if q in rows}


def stats(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return mean, sd / math.sqrt(n)


print(f"| case | quake | rubble Ψ(q) − Ψ(0) | LAMMPS Ψ(q) − Ψ(0) | z |")
print("|---|---|---|---|---|")
missing = []
worst = 0.0
for case in cases:
    mu, j = case.split(":")
    # A seed whose run has not finished (no file, or fewer quakes) is left out and counted.
    runs = {}
    for code in ("rubble", "lammps"):
        runs[code] = []
        for s in seeds:
            path = f"{directory}/mu{mu}_J{j}_seed{s}.{code}.csv"
            g = gains(path) if os.path.exists(path) else {}
            if last in g:
                runs[code].append(g)
            else:
                missing.append(f"{code} μ = {mu}, J* = {j}, seed {s}")
    for q in marks:
        r = stats([g[q] for g in runs["rubble"]]) if runs["rubble"] else (float("nan"), float("nan"))
        l = stats([g[q] for g in runs["lammps"]]) if runs["lammps"] else (float("nan"), float("nan"))
        se = math.sqrt(r[1] ** 2 + l[1] ** 2)
        z = (r[0] - l[0]) / se if se > 0 else float("nan")
        if math.isfinite(z):
            worst = max(worst, abs(z))
        nr, nl = len(runs["rubble"]), len(runs["lammps"])
        print(f"| μ = {mu}, J* = {j} | {q} | {r[0]:.3f} ± {r[1]:.3f} ({nr}) | {l[0]:.3f} ± {l[1]:.3f} ({nl}) | {z:+.2f} |")
print(f"\nSeeds {' '.join(seeds)}; (n) seeds with a finished run; ± is the standard error over them "
      f"(nan from one seed); z = difference / √(se_r² + se_l²), nan where a side has no spread. "
      f"Largest finite |z|: {worst:.2f}.")
if missing:
    print("Not finished: " + "; ".join(missing) + ".")

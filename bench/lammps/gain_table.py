"""Table of the segregation gain Ψ(q) − Ψ(0), rubble against LAMMPS, from bench/lammps/validate.sh's
series. Usage: gain_table.py DIR QUAKES CASE... -- SEED...   (CASE = mu:J, files DIR/mu{mu}_J{J}_seed{s}.{rubble,lammps}.csv)"""
import csv
import math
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
worst = 0.0
for case in cases:
    mu, j = case.split(":")
    runs = {code: [gains(f"{directory}/mu{mu}_J{j}_seed{s}.{code}.csv") for s in seeds] for code in ("rubble", "lammps")}
    for q in marks:
        r = stats([g[q] for g in runs["rubble"]])
        l = stats([g[q] for g in runs["lammps"]])
        z = (r[0] - l[0]) / math.sqrt(r[1] ** 2 + l[1] ** 2) if r[1] + l[1] > 0 else float("nan")
        worst = max(worst, abs(z))
        print(f"| μ = {mu}, J* = {j} | {q} | {r[0]:.3f} ± {r[1]:.3f} | {l[0]:.3f} ± {l[1]:.3f} | {z:+.2f} |")
print(f"\n{len(seeds)} seeds ({' '.join(seeds)}); ± is the standard error over seeds; z = difference / "
      f"√(se_r² + se_l²). Largest |z|: {worst:.2f}.")

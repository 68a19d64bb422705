#!/usr/bin/env python3
"""Markdown table of segregation gains from series.csv files (docs/FLYWHEELS.md, "Departures"):
per file Ψ(0), the gain Ψ(q) − Ψ(0) at q = 10, 25, 50 and the last quake, the gain from quake 10
to the last (which leaves out the first quakes' transient, where the collapse still settles), and
the rotational energy at the period ends from quake 10 on (min–max). Files whose names differ
only in _seedN are also summarised as mean ± standard error over the seeds.
A series.csv inside a run directory is named by the directory (a sweep's job index and -seedN
left out of the group's name). --at Q reads every series at quake Q instead of its last (a file
without quake Q is left out, and says so on stderr).
Run: bench/seg_gain_table.py [--at Q] SERIES.csv [...]"""
import csv
import math
import re
import sys


def load(path):
    with open(path) as f:
        return {int(float(r["quake"])): r for r in csv.DictReader(f) if float(r["quake"]) >= 0}


def stats(v):
    n = len(v)
    m = sum(v) / n
    se = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1) / n) if n > 1 else float("nan")
    return m, se, n


rows, groups = [], {}
args = sys.argv[1:]
at = None
if args[:1] == ["--at"]:
    at, args = int(args[1]), args[2:]
for path in args:
    r = load(path)
    last = max(r) if at is None else at
    if last not in r:
        print(f"seg_gain_table.py: {path} has no quake {last}, left out", file=sys.stderr)
        continue
    r = {q: v for q, v in r.items() if q <= last}
    psi = {q: float(r[q]["Psi"]) for q in r}
    marks = [q for q in (10, 25, 50) if q < last] + [last]
    gains = {q: psi[q] - psi[0] for q in marks}
    late = psi[last] - psi[10] if 10 in psi else float("nan")
    erot = [float(r[q]["rotational"]) for q in r if q >= 10]
    parts = path.rstrip("/").split("/")
    name = parts[-2] if parts[-1] == "series.csv" and len(parts) > 1 else parts[-1].removesuffix(".csv")
    rows.append((name, psi[0], gains, late, min(erot), max(erot), last))
    key = re.sub(r"^\d{3}-", "", re.sub(r"[_-]seed\d+", "", name))
    groups.setdefault((key, last), []).append((gains[last], late))

print("| series | Ψ(0) | gain at 10 | 25 | 50 | last (quake) | gain 10 → last | E_rot from quake 10 [J] |")
print("|---|---|---|---|---|---|---|---|")
for name, p0, g, late, lo, hi, last in rows:
    gs = [f"{g[q]:.3f}" if q in g else "–" for q in (10, 25, 50)]
    print(f"| {name} | {p0:+.3f} | {' | '.join(gs)} | {g[last]:.3f} ({last}) | {late:.3f} | {lo:.1f}–{hi:.1f} |")
multi = {k: v for k, v in groups.items() if len(v) > 1}
if multi:
    print("\n| over seeds | n | gain at last quake | gain 10 → last |")
    print("|---|---|---|---|")
    for (key, last), v in multi.items():
        a, b = stats([x for x, _ in v]), stats([y for _, y in v])
        pm = lambda m, se: f"{m:.4f} ± {se:.4f}" if se < 0.001 else f"{m:.3f} ± {se:.3f}"
        print(f"| {key} (quake {last}) | {a[2]} | {pm(a[0], a[1])} | {pm(b[0], b[1])} |")

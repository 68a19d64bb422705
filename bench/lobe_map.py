#!/usr/bin/env python3
"""Map of the lobe search (paper Fig. 12, docs/REPRODUCTION.md): for every run directory given
(or every run of a sweep directory), its parameters (μ, T_S, J*, g, grain counts, departures) from
scene.toml and, from series.csv, the quakes run, the largest lobe significance A_max / noise over
the rows (docs/OBSERVABLES.md: lobes are counted where it exceeds 3) with its quake and mode, and
how many rows counted lobes, and whether the largest significance is beyond chance for the rows
searched (below); markdown on stdout, one row per run, then the largest significance per parameter
point (the seeds of one point together).

Beyond chance: a row's threshold of 3 is for one row (false-positive probability e^-9 per mode);
a run searches N rows of 8 modes, and under the null (grains placed at random) each A_k / noise
exceeds s with probability e^(-s^2), so the largest of the run's 8 N exceeds s with probability at
most 8 N e^(-s^2) (Bonferroni). The run has lobes beyond chance when its largest significance
exceeds s_N = sqrt(ln(8 N / 0.05)), a family-wise false-positive rate of 5 % (3.46 for 1000
rows). Rows of one run are correlated in time, so the N tests are fewer in effect and s_N is
conservative.
Run: bench/lobe_map.py DIR [DIR ...]"""
import csv
import math
import os
import sys
import tomllib


def runs_of(path):
    if os.path.isfile(os.path.join(path, "series.csv")):
        return [path]
    sub = os.path.join(path, "runs")
    if os.path.isdir(sub):
        return sorted(os.path.join(sub, d) for d in os.listdir(sub)
                      if os.path.isfile(os.path.join(sub, d, "series.csv")))
    return []


# Family-wise false-positive rate of "this run has lobes" and the modes tested per row (k = 1..8).
FAMILY_ALPHA, MODES = 0.05, 8


def chance_threshold(rows_searched):
    """Largest significance that 8 N null tests reach with probability FAMILY_ALPHA (docstring)."""
    return math.sqrt(math.log(MODES * max(rows_searched, 1) / FAMILY_ALPHA))


# A row whose centre of mass is this far from O [m] is off O (a grain radius is 0.4-1.2 m).
COM_OFF_O = 0.1

# The departure.* defaults (sim/scene.h, DepartureDef): a scene file written since session 7
# spells out every key, so a departure is a value away from these, not any value that is set.
PAPER_LAW = {"rolling_omega": 0.001, "slide_reset": False, "spin_reset": False,
             "inertia_rule": "grain"}


def fmt(v):
    return "∞" if math.isinf(v) else f"{v:g}"


rows, points = [], {}
for arg in sys.argv[1:]:
    found = runs_of(arg)
    if not found:
        sys.exit(f"lobe_map.py: {arg} is neither a run nor a sweep directory (no series.csv)")
    for run in found:
        with open(os.path.join(run, "scene.toml"), "rb") as f:
            scene = tomllib.load(f)
        g, c, q = scene["grains"], scene["contact"], scene["quake"]
        dep = scene.get("departure", {})
        departures = ", ".join(f"{k} {v}" if isinstance(v, (str, bool)) else f"{k} {v:g}"
                               for k, v in dep.items() if v != PAPER_LAW.get(k, 0)) or "–"
        # g, and "(com)" when the field points at the centre of mass (field.centre = com)
        field = scene["field"]
        gfield = fmt(field["g"]) + (" (com)" if field.get("centre", "origin") == "com" else "")
        point = (c["mu"], q["duration"], float(g["inertia_scale"]), gfield,
                 g["n_large"], g["n_small"], departures)
        best, best_q, best_k, counted, last, off, away, searched = 0.0, 0, 0, 0, 0, 0.0, None, 0
        with open(os.path.join(run, "series.csv")) as f:
            for r in csv.DictReader(f):
                quake = int(float(r["quake"]))
                if quake < 0:
                    continue
                last = quake
                # The lobe measure is taken about O: once the centre of mass has left O (the
                # parametric runaway of docs/PHYSICS.md, "The centre-of-mass mode") its "lobes"
                # are the pile's displacement, so such rows are not searched.
                com = float(r.get("com_offset") or 0.0)
                off = max(off, com) if math.isfinite(com) else math.inf
                if not com < COM_OFF_O:
                    away = quake if away is None else away
                    continue
                searched += 1
                s = float(r["lobe_significance"])
                lobes = int(float(r["lobes"]))
                counted += lobes > 0
                if s > best:
                    best, best_q, best_k = s, quake, lobes
        beyond = best > chance_threshold(searched)
        rows.append((run, point, last, best, best_q, best_k, counted, off, away, searched, beyond))
        p = points.setdefault(point, [0.0, 0, 0, 0, 0])
        p[0] = max(p[0], best)
        p[1] += 1
        p[2] += last if away is None else away  # the quakes searched
        p[3] += counted
        p[4] += beyond

print("| run | μ | T_S [s] | J* | g | large/small | departures | quakes | max significance (quake, lobes) | rows with lobes | beyond chance (s_N) | max centre-of-mass offset [m] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for run, (mu, ts, js, gv, nl, ns, dep), last, best, bq, bk, counted, off, away, searched, beyond in rows:
    left = "" if away is None else f" (off O from quake {away}: later rows not searched)"
    print(f"| {os.path.basename(run)} | {fmt(mu)} | {fmt(ts)} | {fmt(js)} | {gv} | {nl}/{ns} | {dep} "
          f"| {last} | {best:.2f} ({bq}, {bk}) | {counted} | {'yes' if beyond else 'no'} "
          f"({chance_threshold(searched):.2f}) | {off:.2g}{left} |")
print()
print("| point: μ, T_S, J*, g, large/small, departures | runs | quakes searched in all | max significance | rows with lobes | runs with lobes beyond chance |")
print("|---|---|---|---|---|---|")
for (mu, ts, js, gv, nl, ns, dep), (best, n, quakes, counted, beyond) in sorted(points.items(), key=str):
    print(f"| {fmt(mu)}, {fmt(ts)}, {fmt(js)}, {gv}, {nl}/{ns}, {dep} | {n} | {quakes} | {best:.2f} "
          f"| {counted} | {beyond} of {n} |")

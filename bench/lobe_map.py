#!/usr/bin/env python3
"""Map of the lobe search (paper Fig. 12, docs/REPRODUCTION.md): for every run directory given
(or every run of a sweep directory, or every run directory in a directory), its parameters (μ, T_S, J*, g, grain counts, departures) from
scene.toml and, from series.csv, the quakes run, the largest lobe significance A_max / noise over
the rows (docs/OBSERVABLES.md: lobes are counted where it exceeds 3) with its quake and mode, and
how many rows counted lobes, and whether the largest significance is beyond chance for the rows
searched (below); markdown on stdout, one row per run, then the largest significance per parameter
point (the seeds of one point together; a point is also keyed by dt, named when it is not the
default). A run whose series.csv is byte for byte another's, or its beginning (a repeat kept as
a determinism check, a frames run of a sweep job), is listed but counted in no point.

Beyond chance: a row's threshold of 3 is for one row (false-positive probability e^-9 per mode);
a run searches N rows of 8 modes, and under the null (grains placed at random) each A_k / noise
exceeds s with probability e^(-s^2), so the largest of the run's 8 N exceeds s with probability at
most 8 N e^(-s^2) (Bonferroni). The run has lobes beyond chance when its largest significance
exceeds s_N = sqrt(ln(8 N / 0.05)), a family-wise false-positive rate of 5 % (3.46 for 1000
rows). Rows of one run are correlated in time, so the N tests are fewer in effect and s_N is
conservative.
Run: bench/lobe_map.py DIR [DIR ...]   (RUBBLE=path/to/rubble, default build/rubble)"""
import csv
import math
import os
import subprocess
import sys
import tomllib


def runs_of(path):
    if os.path.isfile(os.path.join(path, "series.csv")):
        return [path]
    # a sweep (DIR/runs/*), else a directory of runs (DIR/*, e.g. docs/results/fig12_runs)
    sub = os.path.join(path, "runs")
    if not os.path.isdir(sub):
        sub = path
    if not os.path.isdir(sub):
        return []
    return sorted(os.path.join(sub, d) for d in os.listdir(sub)
                  if os.path.isfile(os.path.join(sub, d, "series.csv")))


# Family-wise false-positive rate of "this run has lobes" and the modes tested per row (k = 1..8).
FAMILY_ALPHA, MODES = 0.05, 8


def chance_threshold(rows_searched):
    """Largest significance that 8 N null tests reach with probability FAMILY_ALPHA (docstring)."""
    return math.sqrt(math.log(MODES * max(rows_searched, 1) / FAMILY_ALPHA))


# A row whose centre of mass is this far from O [m] is off O (a grain radius is 0.4-1.2 m).
COM_OFF_O = 0.1

def default_keys():
    """The scene defaults, from the build's own key table (`rubble keys`, $RUBBLE or
    build/rubble): a scene file written since session 7 spells out every key, so a departure is a
    value away from the departure.* defaults, not any value that is set."""
    exe = os.environ.get("RUBBLE", "build/rubble")
    try:
        out = subprocess.run([exe, "keys"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"lobe_map.py: cannot list the scene keys with '{exe} keys' ({e}); set RUBBLE to a rubble binary")
    return tomllib.loads(out)


DEFAULTS = default_keys()
PAPER_LAW, DEFAULT_DT = DEFAULTS["departure"], DEFAULTS["dt"]


def fmt(v):
    return "∞" if math.isinf(v) else f"{v:g}"


runs = []
for arg in sys.argv[1:]:
    found = runs_of(arg)
    if not found:
        sys.exit(f"lobe_map.py: {arg} is neither a run nor a sweep directory (no series.csv)")
    runs += found
series_bytes = {}
for run in runs:
    with open(os.path.join(run, "series.csv"), "rb") as f:
        series_bytes[run] = f.read()


def repeat_of(run):
    """The run this one repeats: one of the same point whose series.csv begins with all of this
    one's (a frames run or a continued copy of a sweep job: the same quakes again), the longer
    one, or of two equal ones the first given; else None."""
    mine = series_bytes[run]
    for other in runs:
        theirs = series_bytes[other]
        if other != run and point_at[other] == point_at[run] and theirs.startswith(mine) and (
                len(theirs) > len(mine) or runs.index(other) < runs.index(run)):
            return other
    return None


def point_of(run):
    """The parameter point of a run: μ, T_S, J*, g (and the field's centre), the grain counts,
    the departures from the paper's law, dt."""
    with open(os.path.join(run, "scene.toml"), "rb") as f:
        scene = tomllib.load(f)
    g, c, q = scene["grains"], scene["contact"], scene["quake"]
    dep = scene.get("departure", {})
    departures = ", ".join(f"{k} {v}" if isinstance(v, (str, bool)) else f"{k} {v:g}"
                           for k, v in dep.items() if v != PAPER_LAW.get(k)) or "–"
    # g, and "(com)" when the field points at the centre of mass (field.centre = com)
    field = scene["field"]
    gfield = fmt(field["g"]) + (" (com)" if field.get("centre", "origin") == "com" else "")
    point = (c["mu"], q["duration"], float(g["inertia_scale"]), gfield,
             g["n_large"], g["n_small"], departures, scene["dt"])
    return point


point_at = {run: point_of(run) for run in runs}
rows, points = [], {}
for run in runs:
    point, repeat = point_at[run], repeat_of(run)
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
    rows.append((run, point, last, best, best_q, best_k, counted, off, away, searched, beyond,
                 repeat))
    if repeat:
        continue
    p = points.setdefault(point, [0.0, 0, 0, 0, 0])
    p[0] = max(p[0], best)
    p[1] += 1
    p[2] += last if away is None else away  # the quakes searched
    p[3] += counted
    p[4] += beyond

def label(run):
    """A run by its sweep (or folder) and its own name: jstar_scan_long/000-inertia_scale100-seed1."""
    parent = os.path.dirname(os.path.normpath(run))
    if os.path.basename(parent) == "runs":
        parent = os.path.dirname(parent)
    return f"{os.path.basename(parent)}/{os.path.basename(run)}"


def dt_note(dt):
    return "" if dt == DEFAULT_DT else f", dt {dt:g} s"


print("| run | μ | T_S [s] | J* | g | large/small | departures | quakes | max significance (quake, lobes) | rows with lobes | beyond chance (s_N) | max centre-of-mass offset [m] | dt [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for (run, (mu, ts, js, gv, nl, ns, dep, dt), last, best, bq, bk, counted, off, away, searched, beyond,
     repeat) in rows:
    left = "" if away is None else f" (off O from quake {away}: later rows not searched)"
    again = "" if repeat is None else f" (series byte-identical to {label(repeat)}'s or its start: not counted again)"
    print(f"| {os.path.basename(run)}{again} | {fmt(mu)} | {fmt(ts)} | {fmt(js)} | {gv} | {nl}/{ns} | {dep} "
          f"| {last} | {best:.2f} ({bq}, {bk}) | {counted} | {'yes' if beyond else 'no'} "
          f"({chance_threshold(searched):.2f}) | {off:.2g}{left} | {dt:g} |")
print()
print("| point: μ, T_S, J*, g, large/small, departures | runs | quakes searched in all | max significance | rows with lobes | runs with lobes beyond chance |")
print("|---|---|---|---|---|---|")
for (mu, ts, js, gv, nl, ns, dep, dt), (best, n, quakes, counted, beyond) in sorted(points.items(), key=str):
    print(f"| {fmt(mu)}, {fmt(ts)}, {fmt(js)}, {gv}, {nl}/{ns}, {dep}{dt_note(dt)} | {n} | {quakes} | {best:.2f} "
          f"| {counted} | {beyond} of {n} |")

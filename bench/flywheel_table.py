#!/usr/bin/env python3
"""Summarises bench/flywheel_study CSVs (docs/FLYWHEELS.md): per file, the rotational energy after
the initial collapse and at the last period end, and the means over quakes 1..N of what each phase
did to it (ΔE_rot of the quake, the collapse and the rest), the rest phase's spin-down time of
Σ J|ω| against the flywheel estimate, the sliding fraction at rest and the torques' coherence in
the collapse. Run: bench/flywheel_table.py FILE.csv [...]  (prints a markdown table).
With --angular first: the same phases for angular momentum instead, Σ J|ω| (the flywheel
reservoir, whatever the signs) and the net spin Σ J ω, with the pile's total about O
(Σ J ω + L_orb about O: the central field exerts no torque about O, and a contact none but its
tangential force times the overlap, F_t (R_i + R_j − d), since the law's lever arm is R)."""
import csv
import math
import sys


def mean(v):
    v = [x for x in v if x == x]
    return sum(v) / len(v) if v else float("nan")



def angular(paths):
    print("| run | Σ J\\|ω\\| after collapse 0 | at last period end | ΔΣ J\\|ω\\| quake | collapse | rest | "
          "mean \\|Σ J ω\\| / Σ J\\|ω\\| at period ends | max \\|Σ J ω + L_orb\\| [kg m²/s] |")
    print("|---|---|---|---|---|---|---|---|")
    for path in paths:
        rows = list(csv.DictReader(open(path)))
        later = [r for r in rows if int(r["quake"]) > 0]
        d = lambda phase: mean([float(r["abs_spin1"]) - float(r["abs_spin0"]) for r in later
                                if r["phase"] == phase])
        ends = [r for r in later if r["phase"] == "rest"]
        net = mean([abs(float(r["spin1"])) / float(r["abs_spin1"]) for r in ends
                    if float(r["abs_spin1"]) > 0])
        total = max(abs(float(r["spin1"]) + float(r["orbital1"])) for r in rows)
        first = [r for r in rows if int(r["quake"]) == 0]
        name = path.rsplit("/", 1)[-1].removesuffix(".csv")
        print(f"| {name} | {float(first[-1]['abs_spin1']):.4g} | {float(rows[-1]['abs_spin1']):.4g} | "
              f"{d('quake'):+.3g} | {d('collapse'):+.3g} | {d('rest'):+.3g} | {net:.3f} | {total:.2g} |")


if len(sys.argv) > 1 and sys.argv[1] == "--angular":
    angular(sys.argv[2:])
    sys.exit(0)
print("| run | E_rot after collapse 0 [J] | E_rot at last period end [J] | ΔE_rot quake [J] | "
      "ΔE_rot collapse [J] | ΔE_rot rest [J] | spin-down [s] | flywheel est. [s] | ratio | "
      "α_S at rest | torque coherence (collapse) | corr(∫τ, Jω) collapse | corr(∫τ, previous ∫τ) collapse | "
      "E_trans at period end [J] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for path in sys.argv[1:]:
    rows = list(csv.DictReader(open(path)))
    f = lambda phase, key: [float(r[key]) for r in rows if r["phase"] == phase and int(r["quake"]) > 0]
    opt = lambda phase, key: f"{mean(f(phase, key)):.2f}" if key in rows[0] else "–"
    first = [r for r in rows if int(r["quake"]) == 0]
    last = rows[-1]
    d = lambda phase: mean([float(r["rot1"]) - float(r["rot0"]) for r in rows
                            if r["phase"] == phase and int(r["quake"]) > 0])
    sd, fw = mean(f("rest", "spin_down_time")), mean(f("rest", "flywheel_time"))
    ends = [float(r["trans1"]) for r in rows if r["phase"] == "rest" and int(r["quake"]) > 0]
    name = path.rsplit("/", 1)[-1].removesuffix(".csv")
    print(f"| {name} | {float(first[-1]['rot1']):.3g} | {float(last['rot1']):.3g} | {d('quake'):+.3g} | "
          f"{d('collapse'):+.3g} | {d('rest'):+.3g} | {sd:.3g} | {fw:.3g} | {sd / fw if fw else math.nan:.3g} | "
          f"{mean(f('rest', 'alpha_s_end')):.3f} | {mean(f('collapse', 'torque_coherence')):.2f} | "
          f"{opt('collapse', 'corr_spin')} | {opt('collapse', 'corr_previous')} | {mean(ends):.3g} |")

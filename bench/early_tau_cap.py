#!/usr/bin/env python3
"""Does a run's early rise bound tau from above? (docs/REPRODUCTION.md, Fig. 4)

For each series.csv: the free-start form Psi0 + (Psi_inf - Psi0)(1 - e^{-n/tau}) with
Psi_inf <= 1 (full segregation, paper eq. 4), its profile SSR(tau) minimised over (Psi_inf, Psi0)
for each tau on a log grid, and the 95 % interval {tau : SSR <= SSR_min e^{3.84/N_eff}}
(eq. F2 of docs/OBSERVABLES.md, N_eff = N (1 - rho)/(1 + rho) from the lag-1 autocorrelation rho
of the best fit's residuals, eq. F1). With Psi_inf capped at 1 a straight rise has a finite upper
end; the script prints it so that it can be checked against the tau a longer run measures.
Usage: bench/early_tau_cap.py RUN/series.csv ...
"""
import csv
import math
import sys


def load(path):
    n, y = [], []
    for r in csv.DictReader(open(path)):
        n.append(float(r["quake"]))
        y.append(float(r["Psi"]))
    return n, y


def profile(n, y, tau, cap=None):
    """min over (Psi_inf, Psi0) of the SSR at this tau, Psi_inf <= cap if given."""
    e = [math.exp(-x / tau) for x in n]
    a = [1 - v for v in e]
    saa, sbb = sum(v * v for v in a), sum(v * v for v in e)
    sab = sum(p * q for p, q in zip(a, e))
    say, sby = sum(p * q for p, q in zip(a, y)), sum(p * q for p, q in zip(e, y))
    det = saa * sbb - sab * sab
    pinf, p0 = (say * sbb - sby * sab) / det, (saa * sby - sab * say) / det
    if cap is not None and pinf > cap:
        pinf = cap
        p0 = sum(p * (q - cap * r) for p, q, r in zip(e, y, a)) / sbb
    res = [p0 * ee + pinf * aa - yy for ee, aa, yy in zip(e, a, y)]
    return sum(v * v for v in res), res


def main():
    grid = [10 ** (k / 40) for k in range(40, 240)]  # tau from 10 to 1e6 quakes
    for path in sys.argv[1:]:
        n, y = load(path)
        best = min(grid, key=lambda t: profile(n, y, t)[0])
        ssr, res = profile(n, y, best)
        rho = max(0.0, sum(res[i] * res[i + 1] for i in range(len(res) - 1)) / sum(v * v for v in res))
        neff = max(4.0, len(res) * (1 - rho) / (1 + rho))
        inside = [t for t in grid if profile(n, y, t, cap=1.0)[0] <= ssr * math.exp(3.84 / neff)]
        span = f"[{min(inside):.0f}, {max(inside):.0f}]" if inside else "none"
        print(f"{path}: {int(n[-1])} quakes, tau with Psi_inf <= 1 in {span} (N_eff {neff:.1f})")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Baseline against solver on one core, robust to a VM whose speed flips (docs/PERFORMANCE.md,
session 10): the AMD EPYC VM moves between a fast and a slow state every few seconds (one thread
at rest 28-31 or 39-41 us per step; a cache line between the vCPUs 37-58 or 235-268 ns), so one
timing of each, minutes or seconds apart, may compare two states. This runs bench_soft_step's
one-thread cases as N repetitions in random interleaved order (Google Benchmark's
--benchmark_enable_random_interleaving) and prints, per case, min / first quartile / median /
max over the repetitions and the baseline/solver ratio of each: the minima compare the fast
state with itself.
Usage: bench/interleaved_ratio.py [BENCH_BINARY] [--repetitions N]
"""
import json
import statistics
import subprocess
import sys
import tempfile

binary = "build/bench/bench_soft_step"
reps = 20
args = sys.argv[1:]
while args:
    a = args.pop(0)
    if a == "--repetitions":
        reps = int(args.pop(0))
    else:
        binary = a
with tempfile.NamedTemporaryFile(suffix=".json") as out:
    subprocess.run([binary, "--benchmark_filter=BM_SoftStep(AtRest|Collapse)/baseline:./threads:1/parts:1",
                    f"--benchmark_repetitions={reps}", "--benchmark_enable_random_interleaving=true",
                    f"--benchmark_out={out.name}", "--benchmark_out_format=json"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    data = json.load(open(out.name))
times = {}
for b in data["benchmarks"]:
    if b.get("run_type") == "iteration":
        times.setdefault(b["run_name"].split("/iterations")[0], []).append(b["real_time"])
stats = {}
print("| case | n | min | q25 | median | max (us per step) |\n|---|---|---|---|---|---|")
for name in sorted(times):
    v = sorted(times[name])
    stats[name] = (v[0], v[len(v) // 4], statistics.median(v), v[-1])
    print(f"| {name} | {len(v)} | " + " | ".join(f"{x:.1f}" for x in stats[name]) + " |")
for case in ("Collapse", "AtRest"):
    base = stats.get(f"BM_SoftStep{case}/baseline:1/threads:1/parts:1")
    solver = stats.get(f"BM_SoftStep{case}/baseline:0/threads:1/parts:1")
    if base and solver:
        print(f"{case}: baseline / solver  min {base[0] / solver[0]:.2f}x  q25 {base[1] / solver[1]:.2f}x"
              f"  median {base[2] / solver[2]:.2f}x")

#!/usr/bin/env bash
# Copies what a sweep directory's results are (docs/CAMPAIGNS.md) into DEST, leaving out what is
# big or machine-bound: checkpoints, trajectories, frames, temporaries. Run it while the sweep
# runs or after: series.csv and summary.json are written atomically with each checkpoint, so a
# running job's copy is its last checkpoint's state. `rubble sweep status DEST` and
# `rubble report DEST` work on the copy.
# With --checkpoints, the checkpoint.bin of every job not yet completed is copied too (about
# 110 kB for 1000 grains), so the copy itself can be resumed on another machine
# (`rubble sweep --resume --out COPY`) instead of rerunning those jobs from quake 0.
# Usage: scripts/collect_sweep.sh [--checkpoints] SWEEP_DIR DEST
set -euo pipefail
checkpoints=0
if [ "${1:-}" = --checkpoints ]; then checkpoints=1; shift; fi
if [ $# -ne 2 ]; then echo "usage: $0 [--checkpoints] SWEEP_DIR DEST" >&2; exit 2; fi
src=$1 dest=$2
if [ ! -f "$src/jobs.csv" ]; then echo "$0: $src is not a sweep directory (no jobs.csv)" >&2; exit 2; fi
mkdir -p "$dest"
for f in sweep.toml base_scene.toml name jobs.csv results.csv; do
  [ -f "$src/$f" ] && cp "$src/$f" "$dest/$f"
done
for d in state logs; do
  [ -d "$src/$d" ] && mkdir -p "$dest/$d" && cp "$src/$d"/* "$dest/$d"/ 2>/dev/null || true
done
for run in "$src"/runs/*/; do
  [ -d "$run" ] || continue
  id=$(basename "$run")
  mkdir -p "$dest/runs/$id"
  for f in scene.toml series.csv summary.json log.txt; do
    [ -f "$run/$f" ] && cp "$run/$f" "$dest/runs/$id/$f"
  done
  if grep -q '"status": *"completed"' "$run/summary.json" 2> /dev/null; then
    rm -f "$dest/runs/$id/checkpoint.bin"  # an earlier collect's, of the unfinished job: stale
  elif [ "$checkpoints" = 1 ] && [ -f "$run/checkpoint.bin" ]; then
    cp "$run/checkpoint.bin" "$dest/runs/$id/checkpoint.bin"
  fi
done
echo "collected $(ls "$dest/runs" 2>/dev/null | wc -l) runs of $src into $dest"

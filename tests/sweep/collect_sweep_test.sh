#!/usr/bin/env bash
# scripts/collect_sweep.sh on a sweep directory written by hand: results copied, checkpoints and
# trajectories left out, except (--checkpoints) the checkpoint of a job not completed; and a
# checkpoint an earlier collect copied for a job that has completed since is removed from the
# copy (it would resume a finished run from its old state).
. "$(dirname "$0")/../lib/prelude.sh" collect_sweep_test "$@"
collect=$tests/../scripts/collect_sweep.sh
src=$work/sweep dest=$work/copy
mkdir -p "$src/runs/000-a" "$src/runs/001-b" "$src/state" "$src/logs"
echo "job,id" > "$src/jobs.csv"
echo "name" > "$src/name"
for r in 000-a 001-b; do
  echo "quake,Psi" > "$src/runs/$r/series.csv"
  echo "$r checkpoint" > "$src/runs/$r/checkpoint.bin"
  echo "frames" > "$src/runs/$r/trajectory.bin"
done
echo '{"status": "running"}' > "$src/runs/000-a/summary.json"
echo '{"status": "running"}' > "$src/runs/001-b/summary.json"

bash "$collect" --checkpoints "$src" "$dest" > /dev/null || fail "first collect failed"
[ -f "$dest/runs/000-a/checkpoint.bin" ] || fail "the unfinished job's checkpoint was not copied"
[ -f "$dest/runs/000-a/series.csv" ] || fail "series.csv not copied"
[ ! -e "$dest/runs/000-a/trajectory.bin" ] || fail "a trajectory was copied"

echo '{"status": "completed"}' > "$src/runs/000-a/summary.json"  # job 0 finishes
bash "$collect" --checkpoints "$src" "$dest" > /dev/null || fail "second collect failed"
[ ! -e "$dest/runs/000-a/checkpoint.bin" ] || fail "the finished job's stale checkpoint stayed"
cmp -s "$src/runs/001-b/checkpoint.bin" "$dest/runs/001-b/checkpoint.bin" ||
  fail "the unfinished job's checkpoint is not its latest"
grep -q completed "$dest/runs/000-a/summary.json" || fail "summary.json not updated"

bash "$collect" "$src" "$work/plain" > /dev/null || fail "collect without --checkpoints failed"
[ ! -e "$work/plain/runs/001-b/checkpoint.bin" ] || fail "a checkpoint was copied without --checkpoints"
bash "$collect" "$work/nothing" "$work/x" 2> /dev/null && fail "a directory without jobs.csv was accepted"
echo "collect_sweep: ok"

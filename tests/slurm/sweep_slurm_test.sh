#!/usr/bin/env bash
# `rubble sweep --slurm` against a real Slurm: starts a one-node cluster (scripts/slurm/cluster.sh),
# submits a 4-job sweep of tiny scenes as a job array and waits for it, checks every run
# directory and the aggregated results.csv, runs the same sweep with --jobs 2 locally and
# requires the same table and series bit for bit; then a job is made unfinished again and
# `--resume --slurm --dry-run` writes an array of only that job. Stops the daemons.
# Run: tests/slurm/sweep_slurm_test.sh RUBBLE WORKDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/tests/lib/prelude.sh" sweep_slurm_test.sh "$@"
cluster="$work/cluster"
cleanup() { "$root/scripts/slurm/cluster.sh" stop "$cluster" > /dev/null 2>&1 || true; }
trap cleanup EXIT
"$root/scripts/slurm/cluster.sh" start "$cluster"
. "$cluster/env.sh"

cp "$root/tests/sweep/tiny_scene.toml" tiny.toml
cat > mu.toml << 'TOML'
name = "slurm-mu"
scene = "tiny.toml"
quakes = 3
seeds = [1, 2]
[parameters]
"contact.mu" = [0.3, 0.8]
TOML
"$rubble" sweep mu.toml --out on_slurm --slurm --wait --time 00:10:00 > slurm.out 2>&1 ||
  { cat slurm.out; for f in on_slurm/logs/*; do echo "== $f"; cat "$f"; done; fail "slurm sweep"; }
cat slurm.out
grep -q '#SBATCH --array=0-3$' on_slurm/slurm/array.sh || fail "array: $(grep array on_slurm/slurm/array.sh)"
grep -q '4 jobs: 4 done, 0 pending, 0 running, 0 interrupted, 0 failed' slurm.out || fail "status after the array"
for id in 000-mu0.3-seed1 001-mu0.3-seed2 002-mu0.8-seed1 003-mu0.8-seed2; do
  [ "$(wc -l < "on_slurm/runs/$id/series.csv")" -eq 5 ] || fail "$id: series incomplete"
  [ -s "on_slurm/runs/$id/summary.json" ] || fail "$id: no summary.json"
done
for k in 0 1 2 3; do
  grep -q "^job $k .*done" "on_slurm/logs/$k.log" || fail "log of task $k: $(cat "on_slurm/logs/$k.log")"
done
[ "$(wc -l < on_slurm/results.csv)" -eq 5 ] || fail "results.csv: $(cat on_slurm/results.csv)"

"$rubble" sweep mu.toml --out local --jobs 2 > /dev/null
cmp on_slurm/results.csv local/results.csv || fail "Slurm and --jobs 2 tables differ"
cmp on_slurm/jobs.csv local/jobs.csv || fail "Slurm and --jobs 2 job lists differ"
for id in 000-mu0.3-seed1 001-mu0.3-seed2 002-mu0.8-seed1 003-mu0.8-seed2; do
  cmp "on_slurm/runs/$id/series.csv" "local/runs/$id/series.csv" || fail "$id: series differ"
done

# Resubmission covers only what is unfinished.
rm -rf on_slurm/runs/002-mu0.8-seed1 on_slurm/state/2
"$rubble" sweep --resume --out on_slurm --slurm --dry-run > resume.out
grep -q '#SBATCH --array=2$' on_slurm/slurm/array.sh || fail "resubmission: $(grep array on_slurm/slurm/array.sh)"

"$root/scripts/slurm/cluster.sh" stop "$cluster"
trap - EXIT
if "$root/scripts/slurm/cluster.sh" status "$cluster" | grep -q ': running'; then fail "a daemon survived stop"; fi
echo "slurm sweep: 4 array tasks done, table identical to --jobs 2, resubmission of job 2 only"

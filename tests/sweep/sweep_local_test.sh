#!/usr/bin/env bash
# `rubble sweep` on this machine: a 2 × 2 sweep with --jobs 2 writes jobs.csv, every run
# directory and results.csv; a job that fails is reported with its log while the others finish;
# an interrupted sweep shows how far each job got and resumes to exactly the series of an
# uninterrupted one; bad sweep files are
# refused with their reason and exit 2, and nothing is written for them.
# Run: tests/sweep/sweep_local_test.sh RUBBLE WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../lib/prelude.sh" sweep_local_test.sh "$@"
cp "$here/tiny_scene.toml" tiny.toml

cat > mu.toml << 'TOML'
name = "mu"
scene = "tiny.toml"
quakes = 3
seeds = [1, 2]
[parameters]
"contact.mu" = [0.3, 0.8]
TOML
"$rubble" sweep mu.toml --out a --jobs 2 > a.out 2>&1 || { cat a.out; fail "sweep exited $?"; }
[ "$(cat a/jobs.csv)" = "$(printf 'job,id,backend,seed,contact.mu,quakes\n0,000-mu0.3-seed1,soft,1,0.3,3\n1,001-mu0.3-seed2,soft,2,0.3,3\n2,002-mu0.8-seed1,soft,1,0.8,3\n3,003-mu0.8-seed2,soft,2,0.8,3')" ] ||
  fail "jobs.csv: $(cat a/jobs.csv)"
for id in 000-mu0.3-seed1 001-mu0.3-seed2 002-mu0.8-seed1 003-mu0.8-seed2; do
  # quakes 0..3: a header and 4 rows; the job's own scene in its run directory.
  [ "$(wc -l < "a/runs/$id/series.csv")" -eq 5 ] || fail "$id: series has $(wc -l < "a/runs/$id/series.csv") lines"
  grep -q '^seed = '"${id##*seed}" "a/runs/$id/scene.toml" || fail "$id: scene.toml has another seed"
done
grep -q '^mu = 0.8' a/runs/002-mu0.8-seed1/scene.toml || fail "job 2 does not run mu = 0.8"
[ "$(wc -l < a/results.csv)" -eq 5 ] || fail "results.csv: $(cat a/results.csv)"
"$rubble" sweep status a | grep -q '4 jobs: 4 done, 0 pending' || fail "status: $("$rubble" sweep status a)"
# The same sweep again, one job at a time: the same table, bit for bit.
"$rubble" sweep mu.toml --out b --jobs 1 > /dev/null
cmp a/results.csv b/results.csv || fail "--jobs 1 and --jobs 2 disagree"
# A second start on the same directory is refused; --resume finds nothing left to do.
if "$rubble" sweep mu.toml --out a > again.out 2>&1; then fail "a second start was accepted"; fi
grep -q 'already holds a sweep: --resume continues it' again.out || fail "$(cat again.out)"
"$rubble" sweep --resume --out a | grep -q 'every job' || fail "resume of a finished sweep"

# A failing job (a time step far past its limit) is reported with its log; the others finish.
cat > dt.toml << 'TOML'
scene = "tiny.toml"
quakes = 2
[set]
allow_unstable_dt = true
[parameters]
dt = [5e-4, 0.08, 4e-4]
TOML
if "$rubble" sweep dt.toml --out c --jobs 2 > c.out 2>&1; then fail "a sweep with a failed job exited 0"; fi
grep -q 'job 1 (001-dt0.08-seed1) FAILED' c.out || { cat c.out; fail "the failure is not reported"; }
grep -q 'log c/logs/1.log' c.out || fail "the failure does not point at its log"
grep -q 'overlap' c.out || fail "the log's reason is not shown"
"$rubble" sweep status c > c.status || true
grep -q '3 jobs: 2 done, 0 pending, 0 running, 0 interrupted, 1 failed' c.status || fail "$(cat c.status)"
[ "$(wc -l < c/results.csv)" -eq 3 ] || fail "results.csv should hold the 2 done jobs"

# Interrupted (SIGTERM to the pool), then resumed: the series equal an uninterrupted sweep's.
cat > long.toml << 'TOML'
scene = "tiny.toml"
quakes = 1500
seeds = [1, 2]
TOML
"$rubble" sweep long.toml --out d --jobs 2 > d.out 2>&1 &
pool=$!
for _ in $(seq 200); do
  grep -q starting d/logs/0.log 2> /dev/null && grep -q starting d/logs/1.log 2> /dev/null && break
  sleep 0.05
done
sleep 0.5
kill -TERM "$pool"
code=0
wait "$pool" || code=$?
[ "$code" -eq 130 ] || { cat d.out; fail "interrupted sweep exited $code, expected 130"; }
grep -q 'interrupted' d/state/0 d/state/1 || fail "no job was interrupted: $(cat d/state/*)"
# Status names how far each unfinished job's series got.
"$rubble" sweep status d > d.status || true
for id in 000-seed1 001-seed2; do
  last=$(tail -n 1 "d/runs/$id/series.csv" | cut -d, -f1)
  grep -q "($id): .*series at quake $last of 1500" d.status || fail "status of $id (series at $last): $(cat d.status)"
done
"$rubble" sweep --resume --out d --jobs 2 > /dev/null
"$rubble" sweep long.toml --out e --jobs 2 > /dev/null
for id in 000-seed1 001-seed2; do
  cmp "d/runs/$id/series.csv" "e/runs/$id/series.csv" || fail "$id: resumed series differs"
done

# Bad sweep files: each refused with exit 2 and its reason; nothing written.
check_refused() {  # FILE-TEXT EXPECTED-MESSAGE [extra args]
  printf '%b' "$1" > bad.toml
  local code=0
  "$rubble" sweep bad.toml --out bad_out "${@:3}" > bad.out 2>&1 || code=$?
  [ "$code" -eq 2 ] || { cat bad.out; fail "exit $code for: $2"; }
  grep -q -- "$2" bad.out || { cat bad.out; fail "message lacks: $2"; }
  [ ! -e bad_out ] || fail "a refused sweep wrote bad_out"
}
check_refused 'scene = "tiny.toml"\nquakes = 3\nseed = 2\n' "unknown key 'seed'"
check_refused 'scene = "tiny.toml"\nquakes = 3\n[parameters]\n"contact.mu" = []\n' "'contact.mu' is an empty list"
check_refused 'scene = "tiny.toml"\nquakes = 3\n[parameters]\n"contact.friction" = [0.2]\n' "'contact.friction' is not a scene key"
check_refused 'scene = "tiny.toml"\nquakes = 3\n[parameters]\n"contact.mu" = [0.2, -1]\n' "job 1"
check_refused 'scene = "tiny.toml"\nquakes = 3\nseeds = 10001\n' "expands to 10001 jobs, more than 10000"
# --force lifts the limit (here as far as a dry run, which expands and checks every job).
printf 'scene = "tiny.toml"\nquakes = 3\nseeds = 10001\n' > big.toml
"$rubble" sweep big.toml --out big --force --dry-run > big.out 2>&1 || { tail -3 big.out; fail "--force --dry-run"; }
tail -1 big.out | grep -q 'dry run: 10001 jobs to run' || fail "$(tail -1 big.out)"
[ "$(wc -l < big/jobs.csv)" -eq 10002 ] || fail "big/jobs.csv"
[ -z "$(ls big/runs)" ] || fail "a dry run ran jobs"
echo "sweep local: table, failures, resume and refusals as expected"

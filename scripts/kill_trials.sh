#!/usr/bin/env bash
# Kill -9 trials (docs/RELIABILITY.md, "Kill and resume"): a small run is killed with SIGKILL at
# random moments, resumed (and killed again) until it completes, and its files are compared
# byte for byte with those of the same run made without interruption.
#
#   scripts/kill_trials.sh [TRIALS] [KILLS_PER_TRIAL]   (defaults 10 and 3)
#
# Prints one line per trial and a last line "kill trials: N of N identical"; exits 1 if any
# trial's series.csv, checkpoint.bin or trajectory.bin differs or a resume fails.
set -euo pipefail
cd "$(dirname "$0")/.."
rubble=${RUBBLE:-$(pwd)/build/rubble}
trials=${1:-10}
kills=${2:-3}
work=$(mktemp -d /tmp/rubble-kill.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp tests/scenes/small_pile.toml "$work/scene.toml"  # 100 grains, 2 s periods
# A resume takes its recording plan from the checkpoint, so only the start names the frames.
args=(--quakes 40 --checkpoint-seconds 0.2)
frames=(--frames-quakes 3 --frames-every 0.1s)
t0=$(date +%s%N)
"$rubble" run "$work/scene.toml" "${args[@]}" "${frames[@]}" --out "$work/straight" > /dev/null
# Kill moments are drawn over the straight run's duration, so most kills land mid-run.
span_ms=$(( ($(date +%s%N) - t0) / 1000000 ))
same=0
for t in $(seq 1 "$trials"); do
  out="$work/t$t"
  killed=0
  # Start, then kill at a random moment (within the straight run's duration) up to $kills
  # times; then finish.
  for k in $(seq 1 "$kills"); do
    # A directory killed before its first checkpoint holds nothing to keep: start it again.
    if [ -e "$out/checkpoint.bin" ]; then
      "$rubble" run --resume "${args[@]}" --out "$out" > /dev/null 2>&1 &
    else
      "$rubble" run "$work/scene.toml" "${args[@]}" "${frames[@]}" --force --out "$out" \
        > /dev/null 2>&1 &
    fi
    pid=$!
    sleep "$(awk -v s="$RANDOM" -v m="$span_ms" 'BEGIN { printf "%.3f", (s % (m + 1)) / 1000 }')"
    if kill -KILL "$pid" 2> /dev/null; then killed=$((killed + 1)); fi
    wait "$pid" 2> /dev/null || true
    [ -e "$out/summary.json" ] && grep -q '"status": "completed"' "$out/summary.json" && break
  done
  if [ -e "$out/checkpoint.bin" ]; then
    "$rubble" run --resume "${args[@]}" --out "$out" > "$work/resume.log" 2>&1 ||
      { echo "trial $t: resume failed"; cat "$work/resume.log"; continue; }
  else
    "$rubble" run "$work/scene.toml" "${args[@]}" "${frames[@]}" --force --out "$out" > /dev/null
  fi
  diffs=()
  for f in series.csv checkpoint.bin trajectory.bin; do
    cmp -s "$work/straight/$f" "$out/$f" || diffs+=("$f")
  done
  if [ ${#diffs[@]} -eq 0 ]; then
    same=$((same + 1))
    echo "trial $t: killed $killed times, identical"
  else
    echo "trial $t: killed $killed times, DIFFERENT: ${diffs[*]}"
  fi
done
echo "kill trials: $same of $trials identical"
[ "$same" -eq "$trials" ]

#!/usr/bin/env bash
# Fuzzes rubble's readers with libFuzzer (docs/RELIABILITY.md, "Fuzzing"), each for a bounded time.
#
#   scripts/fuzz.sh [SECONDS] [TARGET ...]   build build/fuzz if needed, then fuzz each TARGET
#                                            (scene checkpoint trajectory series; default all)
#                                            for SECONDS (default 60)
#   scripts/fuzz.sh --build-only             build the sanitized targets and the seeds, no run
#   scripts/fuzz.sh --no-build SECONDS T...  fuzz with what is built (ctest -L fuzz)
#
# Seeds: the committed corpus tests/fuzz/seeds/TARGET (the files below as of its commit, and the
# inputs of every crash found, kept as regressions), and FUZZ_DIR/seeds/TARGET made afresh: the
# scene presets (assets/scenes) and the files of two small real runs made by the ordinary build's
# rubble ($RUBBLE, default build/rubble): their scene.toml, series.csv, checkpoint.bin (without
# its checksum, which the checkpoint target appends) and trajectory.bin (after the trajectory
# target's mode byte). The growing corpus stays in
# FUZZ_DIR/corpus/TARGET between runs; a crash is kept in FUZZ_DIR/crashes/TARGET and fails the
# script. FUZZ_SEED=N fixes libFuzzer's seed (ctest does; unset, each run draws one).
# Niced; each target runs alone on one core. One summary line per target:
#   fuzz scene: 123456 executions in 60 s, 0 crashes (corpus 812 inputs)
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
fuzz=${FUZZ_DIR:-$src/build/fuzz}
rubble=${RUBBLE:-$src/build/rubble}
all_targets=(scene checkpoint trajectory series)

build=1
run=1
case "${1:-}" in
  --build-only) run=0; shift ;;
  --no-build) build=0; shift ;;
esac
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")

if [ "$build" -eq 1 ]; then
  cmake -S "$src" -B "$fuzz" -DRUBBLE_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang > "$fuzz.configure.log" 2>&1 ||
    { cat "$fuzz.configure.log"; exit 1; }
  nice cmake --build "$fuzz" -j 2 > "$fuzz.build.log" 2>&1 || { tail -40 "$fuzz.build.log"; exit 1; }

  # Seeds from the presets and from real runs (a 10-grain and a 100-grain pile, frames with
  # slow motion and contacts in one of them).
  [ -x "$rubble" ] || { echo "fuzz: $rubble is missing (build rubble first: scripts/build.sh)"; exit 1; }
  seeds="$fuzz/seeds"
  rm -rf "$seeds" "$fuzz/runs"
  mkdir -p "$fuzz/runs" "${all_targets[@]/#/$seeds/}"
  cp assets/scenes/*.toml "$seeds/scene/"
  printf 'name = "tiny"\n[grains]\nn_large = 2\nn_small = 8\n[quake]\nperiod = 1.0\nduration = 0.1\n' \
    > "$fuzz/runs/tiny.toml"
  printf 'name = "small"\n[grains]\nn_large = 20\nn_small = 80\n[quake]\nperiod = 2.0\nduration = 0.2\n' \
    > "$fuzz/runs/small.toml"
  "$rubble" run "$fuzz/runs/tiny.toml" --quakes 3 --out "$fuzz/runs/tiny" \
    --frames-quakes 1 --frames-every 0.2s --frames-contacts > /dev/null
  "$rubble" run "$fuzz/runs/small.toml" --quakes 2 --out "$fuzz/runs/small" > /dev/null
  for r in tiny small; do
    d="$fuzz/runs/$r"
    cp "$fuzz/runs/$r.toml" "$seeds/scene/$r.toml"
    cp "$d/scene.toml" "$seeds/scene/$r-resolved.toml"
    cp "$d/series.csv" "$seeds/series/$r.csv"
    head -c -8 "$d/checkpoint.bin" > "$seeds/checkpoint/$r.bin"
    { printf '\x00'; cat "$d/trajectory.bin"; } > "$seeds/trajectory/$r-fixed.bin"
    { printf '\x01'; cat "$d/trajectory.bin"; } > "$seeds/trajectory/$r-raw.bin"
  done
fi
[ "$run" -eq 1 ] || { echo "fuzz: targets in $fuzz, seeds in $fuzz/seeds"; exit 0; }

status=0
for t in "${targets[@]}"; do
  bin="$fuzz/tests/fuzz/${t}_fuzz"
  [ -x "$bin" ] || { echo "fuzz: no target '$t' in $fuzz (one of: ${all_targets[*]})"; exit 2; }
  corpus="$fuzz/corpus/$t"
  crashes="$fuzz/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  log="$fuzz/$t.log"
  code=0
  # -rss_limit_mb also caps a single allocation: a size trusted before it is checked shows up
  # as a crash ("malloc(...) exceeds limit"), not as a slow run.
  nice "$bin" "$corpus" "$src/tests/fuzz/seeds/$t" "$fuzz/seeds/$t" -max_total_time="$seconds" -timeout=10 \
    ${FUZZ_SEED:+-seed="$FUZZ_SEED"} \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" > "$log" 2>&1 || code=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  found=$(find "$crashes" -type f | wc -l)
  echo "fuzz $t: ${runs:-0} executions in $seconds s, $found crashes (corpus $(ls "$corpus" | wc -l) inputs)"
  if [ "$code" -ne 0 ] || [ "$found" -ne 0 ]; then
    grep -m 20 -E 'ERROR|SUMMARY|runtime error|==[0-9]+==|#[0-9]+ 0x' "$log" || tail -30 "$log"
    echo "fuzz $t: FAILED (exit $code); log $log, inputs in $crashes"
    status=1
  fi
done
exit $status

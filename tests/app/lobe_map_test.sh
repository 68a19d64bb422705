#!/usr/bin/env bash
# bench/lobe_map.py (docs/results/lobe_map.md): a run's lobes are beyond chance only when its
# largest significance exceeds s_N = sqrt(ln(8 N / 0.05)) for its N rows, not when one row passes
# the per-row threshold 3; the departures column names departing keys only; rows past the
# centre of mass leaving O are not searched.
#   lobe_map_test.sh RUBBLE WORKDIR
set -euo pipefail
. "$(dirname "$0")/../lib/prelude.sh" lobe_map_test.sh "$@"
here=$(dirname "$tests")
tiny_scene tiny.toml
"$rubble" run tiny.toml --quakes 1 --no-frames --out plain > /dev/null
"$rubble" run tiny.toml --quakes 1 --no-frames --set departure.torque_damping=0.7 --out damped > /dev/null
fail() { echo "FAIL: $1"; [ -f map.md ] && cat map.md; exit 1; }  # the prelude's, and the map
# series.csv of 1000 quakes (rows 0-1000, s_N = 3.46): every row at 1, one row at PEAK (quake
# 500; lobes = 3 there when PEAK > 3, as the measure counts them), and the centre of mass 1 m off
# O from quake OFF on
series() {  # PEAK OFF
  echo "quake,lobes,lobe_significance,com_offset"
  local peakLobes=0
  awk "BEGIN { exit !($1 > 3) }" && peakLobes=3
  for q in $(seq 0 1000); do
    s=1.0; l=0
    [ "$q" = 500 ] && { s=$1; l=$peakLobes; }
    c=0; [ "$q" -ge "$2" ] && { c=1.0; s=9.0; l=2; }
    echo "$q,$l,$s,$c"
  done
}
mkdir -p sweep/runs
for name in below above away; do cp -r plain "sweep/runs/$name"; done
series 3.3 5000 > sweep/runs/below/series.csv    # one row past 3, not past s_N
series 3.6 5000 > sweep/runs/above/series.csv    # past s_N
series 3.6 400 > sweep/runs/away/series.csv      # off O before its peak: 9.0 rows not searched
series 1.0 5000 > damped/series.csv
cp -r sweep/runs/above again                     # a byte-identical repeat of "above"
cp -r sweep/runs/below start; head -301 sweep/runs/below/series.csv > start/series.csv  # its start
cp -r plain finer                                # the same point at half the time step
sed -i 's/^dt = 5e-04$/dt = 2.5e-04/; s/^dt = 0.0005$/dt = 0.00025/' finer/scene.toml
grep -q '^dt = 0.00025$\|^dt = 2.5e-04$' finer/scene.toml || fail "test set-up: no top-level dt in scene.toml"
series 3.6 5000 > finer/series.csv; echo "1001,0,1.0,0" >> finer/series.csv
RUBBLE=$rubble python3 "$here/bench/lobe_map.py" sweep damped again start finer > map.md
row() { grep "^| $1 |" map.md || fail "no row for $1"; }
row below | grep -q '| 3.30 (500, 3) | 1 | no (3.46) |' || fail "below: one row past 3 is not beyond chance"
row above | grep -q '| 3.60 (500, 3) | 1 | yes (3.46) |' || fail "above: past s_N is beyond chance"
row away | grep -q '| 1.00 (0, 0) | 0 | no (3.33) |' || fail "away: rows off O must not be searched (400 rows: s_N 3.33)"
row away | grep -q 'off O from quake 400' || fail "away: says where it left O"
row below | grep -q '| – |' || fail "plain scene: no departure"
row damped | grep -q '| torque_damping 0.7 | 1000 | 1.00 (0, 0) | 0 | no (3.46) |' || fail "damped: names its departure"
grep -q ', – | 3 | 2400 | 3.60 | 2 | 1 of 3 |' map.md || fail "the point of the three: 2400 quakes searched, 1 of 3 beyond chance (its repeat not counted)"
row 'again (series byte-identical to sweep/above.s or its start: not counted again)' > /dev/null
grep -q '^| start (series byte-identical to sweep/[a-z]*.s or its start: not counted again) |' map.md || fail "start: a run whose series is another's beginning is a repeat"
grep -q ', –, dt 0.00025 s | 1 | 1001 | 3.60 | 1 | 1 of 1 |' map.md || fail "another dt is another point"
echo "lobe_map_test: ok"

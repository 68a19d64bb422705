#!/usr/bin/env bash
# Collects the paper-figure campaign (the sweeps of examples/sweeps/ run under CAMPAIGN_ROOT/NAME)
# into docs/results/NAME with the checkpoints of unfinished jobs (scripts/collect_sweep.sh), and
# refits every run's summary.json with this build (rubble refit), and remakes each figure from the copy: `rubble report` for Figs. 4, 5-8, 9-10 and the J* scan,
# `rubble plot` for Fig. 3 and its damped variant; the friction sweep's own report (its runs are
# done) is remade too, since the fit rule it shows may have changed. A sweep not started yet is skipped. Reports use
# done jobs only (a sweep directory stands for its done jobs); the plots list finished runs.
# Usage: scripts/paper_reports.sh CAMPAIGN_ROOT     (e.g. /work/campaign-runs)
#        scripts/paper_reports.sh docs/results     (no campaign here: refit and remake from the copy)
set -euo pipefail
root=${1:?usage: scripts/paper_reports.sh CAMPAIGN_ROOT}
rubble=${RUBBLE:-build/rubble}
[ -d "$root" ] || { echo "paper_reports.sh: $root is not a directory" >&2; exit 2; }
root=$(cd "$root" && pwd)
cd "$(dirname "$0")/.."
same=$([ "$root" = "$(pwd)/docs/results" ] && echo 1 || echo 0)  # the copy itself: nothing to collect
for name in fig3 fig4 fig4_long fig5_8 fig5_long fig6_7 fig9_10 jstar_scan jstar_scan_long \
  fig3_torque_damping fig9_10_torque_damping lobe_search lobe_search_com lobe_g2_seeds lobe_g2_more lobe_star; do
  [ -f "$root/$name/jobs.csv" ] || continue
  [ "$same" = 1 ] || scripts/collect_sweep.sh --checkpoints "$root/$name" "docs/results/$name"
  # results.csv and each run's summary.json analysis again with this build's fit rule (the
  # campaign binary wrote them with its own)
  # (status exits 1 when some job failed: a failed job is a result, e.g. lobe_search's g = 2, and
  # the collect goes on; its log is in the folder)
  "$rubble" sweep status "docs/results/$name" > /dev/null || [ $? -eq 1 ]
  runs=()
  for r in "docs/results/$name"/runs/*/; do [ -s "$r/series.csv" ] && runs+=("${r%/}"); done
  [ ${#runs[@]} -gt 0 ] && "$rubble" refit "${runs[@]}" > /dev/null
done
finished() {  # run directories of DIR/runs whose summary says completed
  local r
  for r in "$1"/runs/*/; do
    grep -q '"status": *"completed"' "$r/summary.json" 2> /dev/null && echo "${r%/}"
  done
}
have() { [ -n "$(finished "docs/results/$1")" ]; }
# A report skips a figure it has no values for, so the report folders start empty: a figure the
# current fit rule cannot draw must not survive from an earlier report.
for name in fig4 fig4_long fig5_8 fig5_long fig6_7 fig9_10 fig9_10_torque_damping jstar_scan \
  jstar_scan_long friction; do rm -rf "docs/results/$name/report"; done
rm -rf docs/results/fig4_long/report_pooled
have fig4 && "$rubble" report docs/results/fig4 --out docs/results/fig4/report > /dev/null
# fig4_long alone: beside fig4's 150-quake runs its points would mix two run lengths
have fig4_long && "$rubble" report docs/results/fig4_long --out docs/results/fig4_long/report > /dev/null
# Fig. 4 from the long runs at mu = 0.8, J* = 1e4: T_S = 1.25 s (Fig. 3's 2000 quakes), 1.5 s
# (fig4_long, continued to 2000 quakes) and 1.75 s (fig6_7's 1000-1300 quakes; not fig4_long's
# 600-quake runs of that point: a point's Psi_inf needs every one of its runs determined)
have fig4_long && have fig6_7 && "$rubble" report $(finished docs/results/fig4_long | grep duration1.5-) \
  $(finished docs/results/fig6_7 | grep mu0.8-) $(finished docs/results/fig3 | grep inertia_scale10000-) \
  --out docs/results/fig4_long/report_pooled > /dev/null
# Figs. 5 and 8 from the long runs at one strength: T_S = 1.75 s, J* = 1e4, mu = 0 ... 0.8 over
# 1000 quakes (fig5_long's 0.2, 0.6 beside fig6_7's 0, 0.4, 0.8)
have fig5_long && have fig6_7 && "$rubble" report docs/results/fig5_long docs/results/fig6_7 \
  --out docs/results/fig5_long/report > /dev/null
have fig5_8 && "$rubble" report docs/results/fig5_8 docs/results/friction \
  --out docs/results/fig5_8/report > /dev/null
# Figs. 6-7 at T_S = 1.75 s (mu = 0, 0.4, 0.8), pooled with the other long runs whose fits can
# resolve: Fig. 4's 600-quake T_S = 1.5 s and Fig. 3's 2000-quake runs (not fig4_long's 1.75 s
# runs: the same parameter point as fig6_7's mu = 0.8 at another length, and a point's Psi_inf
# needs every one of its runs determined); with fig5_long's mu = 0.2, 0.6 at T_S = 1.75 s
have fig6_7 && "$rubble" report docs/results/fig6_7 $(finished docs/results/fig5_long) \
  $(finished docs/results/fig4_long | grep duration1.5-) \
  $(finished docs/results/fig3) --out docs/results/fig6_7/report > /dev/null
have fig9_10 && "$rubble" report docs/results/fig9_10 --out docs/results/fig9_10/report > /dev/null
# the damped grid with fig9_10's J* = inf runs as its frozen limit (the damping acts on spin,
# so it changes nothing there); its points have the same J* as fig9_10's and another law, so
# the report stays apart from fig9_10's, and its figures name the departure
have fig9_10_torque_damping && "$rubble" report docs/results/fig9_10_torque_damping \
  $(finished docs/results/fig9_10 | grep inertia_scaleinf) \
  --out docs/results/fig9_10_torque_damping/report > /dev/null
"$rubble" sweep status docs/results/friction > /dev/null
"$rubble" report docs/results/friction --out docs/results/friction/report > /dev/null
# Fig. 12: the lobe measure over every run collected (docs/results/lobe_map.md)
{
  echo "# The lobe search: every run of the campaign (bench/lobe_map.py)"
  echo
  echo "Made by scripts/paper_reports.sh: \`bench/lobe_map.py docs/results/{fig3,fig3_torque_damping,fig4,fig4_long,fig5_8,fig5_long,fig6_7,fig9_10,fig9_10_torque_damping,friction,jstar_scan,jstar_scan_long,lobe_search,lobe_search_com,lobe_g2_seeds,lobe_g2_more,lobe_star,fig12_runs,dt_checks}\`;"
  echo "per run the largest lobe significance over its rows (quake, lobes there), then per"
  echo "parameter point; a row counts lobes above significance 3 (docs/OBSERVABLES.md), and a run has"
  echo "lobes *beyond chance* when its largest significance exceeds s_N = √ln(8 N / 0.05) for its N rows"
  echo "searched (the largest of 8 N null tests stays below s_N with probability 95 %; bench/lobe_map.py)."
  echo "Partial series of unfinished jobs are included: they are what was searched. Runs at another"
  echo "time step are other points (dt named); a run whose series is byte for byte another's is listed"
  echo "and not counted again."
  echo
  RUBBLE="$rubble" python3 bench/lobe_map.py $(for n in fig3 fig3_torque_damping fig4 fig4_long fig5_8 fig5_long fig6_7 fig9_10 \
    fig9_10_torque_damping friction jstar_scan jstar_scan_long lobe_search lobe_search_com lobe_g2_seeds lobe_g2_more lobe_star; do [ -d "docs/results/$n/runs" ] && echo "docs/results/$n"; done) \
    $(for n in fig12_runs dt_checks; do [ -d "docs/results/$n" ] && echo "docs/results/$n"; done)
} > docs/results/lobe_map.md
# the J* scan beside Fig. 3's finished J* = 1e4 and inf runs (the rise panel at the scan's length)
have jstar_scan && "$rubble" report docs/results/jstar_scan $(finished docs/results/fig3) \
  --out docs/results/jstar_scan/report > /dev/null
have jstar_scan_long && "$rubble" report docs/results/jstar_scan_long $(finished docs/results/fig3) \
  --out docs/results/jstar_scan_long/report > /dev/null
have fig3 && "$rubble" plot $(finished docs/results/fig3) --height 1000 --out docs/img/fig3_campaign.png > /dev/null
have fig3_torque_damping && "$rubble" plot $(finished docs/results/fig3_torque_damping) \
  $(finished docs/results/fig3) --height 1000 --out docs/img/fig3_torque_damping.png > /dev/null
echo "paper_reports.sh: collected and reported $(ls -d docs/results/fig* docs/results/jstar_scan 2>/dev/null | wc -l) result folders"

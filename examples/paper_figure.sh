#!/usr/bin/env bash
# One of the paper's figures from its committed sweep file (examples/sweeps/NAME.toml):
#   fig3        Fig. 3: Ψ against quakes, J* = ∞ and 10⁴ (2000 quakes, 3 seeds)  -> rubble plot
#   fig4        Fig. 4: Ψ∞, τ against T_S √g                                    -> rubble report
#   fig5_8      Figs. 5-8: mobility, α_S against μ (with docs/results/friction's μ) -> rubble report
#   fig5_long   Fig. 5 over 1000 quakes at T_S = 1.75 s: μ = 0.2, 0.6 (with docs/results/fig6_7's 0, 0.4, 0.8) -> rubble report
#   fig6_7      Figs. 6-7: τ against 1/d̄, Ψ∞ against d̄_l − d̄_s (T_S = 1.75 s, 1000 q) -> rubble report
#   fig9_10     Figs. 9-10: Ψ∞, τ against J* at μ = 0.5                          -> rubble report
#   jstar_scan  the flywheel scan: μ = 0.8, J* = 10², 10³, 10⁵                   -> rubble report
#   fig9_10_torque_damping  Figs. 9-10's grid with the torque damping departure  -> rubble report
#   lobe_search Fig. 12: lobes over g and grain counts (J* = ∞, 1000 q)          -> rubble report
#
# Full version: the sweep file as committed (its header says how long it takes; the campaign's
# results are in docs/results/NAME), e.g.
#   examples/paper_figure.sh fig4                 # RUN=runs/paper/fig4, OUT=out/paper/fig4
# Short version (ctest examples.paper_figure_NAME): the same grid with fewer quakes and seeds,
#   QUAKES=1 SEEDS=1 examples/paper_figure.sh fig4
# A run that was interrupted continues where it stopped when started again with the same
# QUAKES and SEEDS (rubble sweep --resume).
set -euo pipefail
name=${1:?usage: examples/paper_figure.sh fig3|fig4|fig5_8|fig5_long|fig6_7|fig9_10|jstar_scan|fig9_10_torque_damping|lobe_search}
rubble=${RUBBLE:-build/rubble}
spec=examples/sweeps/$name.toml
[ -f "$spec" ] || { echo "paper_figure.sh: no sweep file $spec" >&2; exit 2; }
run=${RUN:-runs/paper/$name}
out=${OUT:-out/paper/$name}
jobs=${JOBS:-1}

# The short version rewrites quakes and seeds in a copy of the sweep file beside it, so that the
# copy's relative scene path still resolves.
if [ -n "${QUAKES:-}" ] || [ -n "${SEEDS:-}" ]; then
  short=examples/sweeps/.short-$name-$$.toml
  trap 'rm -f "$short"' EXIT
  sed -e "s/^quakes = .*/quakes = ${QUAKES:-2000}/" \
      -e "s/^seeds = .*/seeds = ${SEEDS:-3}/" "$spec" > "$short"
  spec=$short
fi

if [ -f "$run/jobs.csv" ]; then
  "$rubble" sweep --resume --out "$run" --jobs "$jobs"
else
  "$rubble" sweep "$spec" --out "$run" --jobs "$jobs"
fi

if [ "$name" = fig3 ]; then
  mkdir -p "$(dirname "$out")"
  "$rubble" plot "$run"/runs/* --out "$out.png"
else
  extra=()
  [ "$name" = fig5_8 ] && [ -z "${QUAKES:-}${SEEDS:-}" ] && extra=(docs/results/friction)
  [ "$name" = fig5_long ] && [ -z "${QUAKES:-}${SEEDS:-}" ] && extra=(docs/results/fig6_7)
  "$rubble" report "$run" "${extra[@]}" --out "$out"
fi

# the figure this sweep is for must be there
case "$name" in
  fig3) want=$out.png ;;
  fig4) want=$out/fig4_strength.png ;;
  fig5_8 | fig5_long) want=$out/fig5_mobility_vs_mu.png ;;
  fig6_7) want=$out/points.md ;;  # Figs. 6-7 need a fit or a τ bound: none at the short version's 1 quake
  fig9_10 | jstar_scan | fig9_10_torque_damping) want=$out/fig9_10_inertia.png ;;
  lobe_search) want=$out/report.md ;;  # the table's lobe column; a lobe picture needs lobes
esac
[ -s "$want" ] || { echo "paper_figure.sh: $want was not written" >&2; exit 1; }
echo "paper_figure.sh: $name -> $want"

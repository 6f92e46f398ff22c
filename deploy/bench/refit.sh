#!/usr/bin/env bash
# What online model refitting costs (docs/performance.md): the refit benchmark (one
# refit of the cart-pole's learned model on 200 000 transitions, one core), then
# learned-model REMPS on the cart-pole at the shipped scale (50 000 transitions per
# iteration, 2 actors) without refitting (deploy/configs/cartpole_remps_learned.txt)
# and with a refit every 10 iterations (deploy/configs/cartpole_remps_refit.txt: a
# 200 000-transition window plus as many initial transitions), in alternating rounds.
# Per run: the mean wall time per iteration after the first, and the refits' mean
# fit and wait times.
#
#   deploy/bench/refit.sh [OUT_DIR [ROUNDS [ITERATIONS]]]   (about 6 minutes)
# Needs runs/cartpole-model (bash deploy/experiments/cartpole.sh runs/cartpole model).
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=build/bin/remps
out=${1:-runs/bench-refit}
rounds=${2:-2}
iterations=${3:-40}
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
[ -f runs/cartpole-model/model.pb ] ||
  { echo "make the model first: bash deploy/experiments/cartpole.sh runs/cartpole model" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
build/bench/refit_benchmark --benchmark_repetitions=3 --benchmark_report_aggregates_only=true |
  tee "$out/benchmark.txt"
# wall NAME: the mean wall_s of metrics.csv over the iterations after the first.
wall() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") c = i; next }
           NR > 2 { s += $c; n++ } END { printf "%.4f", s / n }' "$out/$1/metrics.csv"
}
echo "round,variant,wall_per_iteration_s,refits,fit_s_mean,wait_s_mean" > "$out/runs.csv"
for round in $(seq 1 "$rounds"); do
  for variant in learned refit; do
    "$remps" run "deploy/configs/cartpole_remps_$variant.txt" --actors 2 \
      --out "$out/$variant-$round" --set iterations="$iterations" > "$out/$variant-$round.log" 2>&1
    refits="0,,"
    if [ -f "$out/$variant-$round/model.csv" ]; then
      refits=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "fit_s") f = i; if ($i == "wait_s") w = i }; next }
                        { fs += $f; ws += $w; n++ } END { printf "%d,%.4f,%.4f", n, fs / n, ws / n }' \
        "$out/$variant-$round/model.csv")
    fi
    echo "$round,$variant,$(wall "$variant-$round"),$refits" | tee -a "$out/runs.csv"
  done
done
column -s, -t "$out/runs.csv"

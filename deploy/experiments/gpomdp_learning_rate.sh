#!/usr/bin/env bash
# How the "G(PO)MDP is much faster than REMPS on the cart-pole" finding depends on
# G(PO)MDP's Adam learning rate (docs/results-cartpole.md): the exact-model cart-pole
# (deploy/configs/cartpole_gpomdp.txt) at learning rates 0.001, 0.003, 0.01 (the
# configs' value) and 0.03, seeds 1-3, 2000 iterations, two runs at a time. Per rate:
# the first iteration with a return >= 1600 on each seed (REMPS: 723-913) and the
# mean return and omega over the last 100 iterations. About 4 minutes on two cores.
#   bash deploy/experiments/gpomdp_learning_rate.sh [RUNS_DIR]
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/gpomdp-learning-rate}
out=docs/data/cartpole/gpomdp_learning_rate.csv
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
rm -rf "$runs"
mkdir -p "$runs" "$(dirname "$out")"
rates="0.001 0.003 0.01 0.03"
jobs=()
for rate in $rates; do
  for seed in 1 2 3; do jobs+=("$rate:$seed"); done
done
for ((i = 0; i < ${#jobs[@]}; i += 2)); do
  for job in "${jobs[@]:i:2}"; do
    rate=${job%:*} seed=${job#*:}
    "$remps" run deploy/configs/cartpole_gpomdp.txt --actors 0 --out "$runs/lr$rate-s$seed" \
      --set seed=$seed --set algorithm.gpomdp.learning_rate=$rate > "$runs/lr$rate-s$seed.log" 2>&1 &
  done
  wait
done
echo "learning_rate,seed,first_iteration_return_1600,return_last100,omega_last100" > "$out"
for rate in $rates; do
  for seed in 1 2 3; do
    awk -F, -v rate=$rate -v seed=$seed '
      NR == 1 { for (i = 1; i <= NF; i++) if ($i == "omega_0") w = i; next }
      { if (first == "" && $4 >= 1600) first = $1; ret[NR] = $4; om[NR] = $w; n = NR }
      END { for (k = n - 99; k <= n; k++) { r += ret[k]; o += om[k] }
            printf "%s,%s,%s,%.1f,%.3f\n", rate, seed, (first == "" ? "never" : first), r / 100, o / 100 }' \
      "$runs/lr$rate-s$seed/metrics.csv"
  done
done >> "$out"
record_provenance gpomdp_learning_rate "$(dirname "$out")" "$runs"
column -s, -t "$out"

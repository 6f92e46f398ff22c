#!/usr/bin/env bash
# The adaptive KL bound on the chain (docs/results-chain.md, "An adaptive KL bound"):
# sampled REMPS with the consistent model from (0.2, 0.8), 10 seeds, 100 iterations,
# fixed ε from 0.01 to 5 against the adaptive bound started at 0.01 and at 2 (limits
# 0.001 and 5 for both), with the dual's primal as the promise and with the projected
# prediction. Per variant: how many seeds reach the global maximum (J > 9.9),
# the median first iteration with J > 2.99 (the local maximum, or beyond), the mean
# final J and the KL of the last iteration (the bound in force). About two minutes.
#   bash deploy/experiments/adaptive_epsilon.sh [RUNS_DIR]
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/adaptive-epsilon}
out=docs/data/chain/adaptive_epsilon.csv
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
rm -rf "$runs"
mkdir -p "$runs" "$(dirname "$out")"
variant() {  # variant NAME --set ...
  local name=$1
  shift
  for seed in $(seq 1 10); do
    "$remps" run deploy/configs/chain_remps.txt --actors 0 --out "$runs/$name-s$seed" \
      --set seed=$seed --set iterations=100 "$@" > "$runs/$name-s$seed.log" 2>&1
  done
  # metrics.csv: iteration 1, j_exact 7, kl 10. Per seed: first iteration with
  # J > 2.99 (or never), final J, final KL.
  for seed in $(seq 1 10); do
    awk -F, 'NR > 1 { if (first == "" && $7 > 2.99) first = $1; last = $7; kl = $10 }
             END { print (first == "" ? "never" : first), last, kl }' \
      "$runs/$name-s$seed/metrics.csv"
  done > "$runs/$name.seeds"
  local median
  median=$(awk '$1 != "never" { print $1 }' "$runs/$name.seeds" | sort -n |
    awk '{ v[NR] = $1 } END { print (NR == 0) ? "never" : v[int((NR + 1) / 2)] }')
  awk -v name="$name" -v median="$median" '
    { n++; if ($2 > 9.9) global++; j += $2; kl = kl (n > 1 ? " " : "") $3 }
    END { printf "%s,%d,%s,%.4f,%s\n", name, global, median, j / n, kl }' "$runs/$name.seeds"
}
echo "variant,seeds_at_global_max,median_first_iteration_j_above_2.99,mean_final_j,final_kl_per_seed" > "$out"
for epsilon in 0.01 0.1 0.5 1 2 5; do
  variant "fixed-$epsilon" --set algorithm.remps.epsilon="$epsilon" >> "$out"
done
variant adaptive-from-0.01 --set algorithm.remps.epsilon=0.01 \
  --set algorithm.remps.adaptive_epsilon.min=0.001 --set algorithm.remps.adaptive_epsilon.max=5 >> "$out"
variant adaptive-from-2 --set algorithm.remps.epsilon=2 \
  --set algorithm.remps.adaptive_epsilon.min=0.001 --set algorithm.remps.adaptive_epsilon.max=5 >> "$out"
projected=(--set algorithm.remps.adaptive_epsilon.min=0.001 --set algorithm.remps.adaptive_epsilon.max=5
           --set algorithm.remps.adaptive_epsilon.prediction=ADAPTIVE_PREDICTION_PROJECTED)
variant projected-from-0.01 --set algorithm.remps.epsilon=0.01 "${projected[@]}" >> "$out"
variant projected-from-2 --set algorithm.remps.epsilon=2 "${projected[@]}" >> "$out"
record_provenance adaptive_epsilon "$(dirname "$out")" "$runs"
column -s, -t "$out"

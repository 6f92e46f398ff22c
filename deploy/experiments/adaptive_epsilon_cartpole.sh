#!/usr/bin/env bash
# The adaptive KL bound on the exact-model cart-pole (docs/results-cartpole.md):
# REMPS (deploy/configs/cartpole_remps.txt) with the thesis's fixed ε = 10⁻³ against
# the adaptive bound started at 10⁻³ within [10⁻⁴, 10⁻²], seeds 1-3, 400 iterations
# (a fifth of the thesis's 2000), two runs at a time. Per run: the first iteration with
# a return >= 1000, the mean return and ω over the last 20 iterations, and the KL of
# the last iteration (the bound in force). About 4 minutes on two cores.
#   bash deploy/experiments/adaptive_epsilon_cartpole.sh [RUNS_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/adaptive-epsilon-cartpole}
out=docs/data/cartpole/adaptive_epsilon.csv
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
rm -rf "$runs"
mkdir -p "$runs" "$(dirname "$out")"
for seed in 1 2 3; do
  "$remps" run deploy/configs/cartpole_remps.txt --actors 0 --out "$runs/fixed-s$seed" \
    --set seed=$seed --set iterations=400 > "$runs/fixed-s$seed.log" 2>&1 &
  "$remps" run deploy/configs/cartpole_remps.txt --actors 0 --out "$runs/adaptive-s$seed" \
    --set seed=$seed --set iterations=400 --set algorithm.remps.adaptive_epsilon.min=0.0001 \
    --set algorithm.remps.adaptive_epsilon.max=0.01 > "$runs/adaptive-s$seed.log" 2>&1 &
  wait
done
echo "variant,seed,first_iteration_return_1000,return_last20,omega_last20,final_kl" > "$out"
for variant in fixed adaptive; do
  for seed in 1 2 3; do
    awk -F, -v v=$variant -v seed=$seed '
      NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "omega_0") w = i; if ($i == "kl") k = i }; next }
      { if (first == "" && $4 >= 1000) first = $1; ret[NR] = $4; om[NR] = $w; kl = $k; n = NR }
      END { for (j = n - 19; j <= n; j++) { r += ret[j]; o += om[j] }
            printf "%s,%s,%s,%.1f,%.3f,%s\n", v, seed, (first == "" ? "never" : first), r / 20, o / 20, kl }' \
      "$runs/$variant-s$seed/metrics.csv"
  done
done >> "$out"
column -s, -t "$out"

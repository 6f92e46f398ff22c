#!/usr/bin/env bash
# G(PO)MDP on the cart-pole (deploy/configs/cartpole_gpomdp.txt: exact model, 250
# episodes per iteration, Adam 0.01) with the thesis's batch standardisation of the
# rewards against scaling them by their spread only (scale_rewards_only), which keeps
# the estimate an estimate of ∇J when episode lengths vary (docs/algorithms.md).
# 10 seeds, 2000 iterations each, two runs at a time. Per variant: the mean return and
# episode length over each seed's last 100 iterations, and the final ω, as the mean
# over seeds with a 95% t-interval. About 4 minutes on two cores.
#   bash deploy/experiments/gpomdp_rewards.sh [RUNS_DIR]
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/gpomdp-rewards}
out=docs/data/cartpole/gpomdp_rewards.csv
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
rm -rf "$runs"
mkdir -p "$runs" "$(dirname "$out")"
for seed in $(seq 1 10); do
  "$remps" run deploy/configs/cartpole_gpomdp.txt --actors 0 --out "$runs/standardised-s$seed" \
    --set seed=$seed > "$runs/standardised-s$seed.log" 2>&1 &
  "$remps" run deploy/configs/cartpole_gpomdp.txt --actors 0 --out "$runs/scaled-s$seed" \
    --set seed=$seed --set algorithm.gpomdp.scale_rewards_only=true > "$runs/scaled-s$seed.log" 2>&1 &
  wait
  echo "gpomdp_rewards: seed $seed of 10 done"
done
# t quantile for 9 degrees of freedom, 97.5%.
summary() {  # summary VARIANT: mean and half-width of return, length, final omega
  for seed in $(seq 1 10); do
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "omega_0") w = i; next }
             { ret[NR] = $4; len[NR] = $5; omega = $w; n = NR }
             END { for (k = n - 99; k <= n; k++) { r += ret[k]; l += len[k] }
                   print r / 100, l / 100, omega }' "$runs/$1-s$seed/metrics.csv"
  done | awk -v name="$1" '
    { for (c = 1; c <= 3; c++) { s[c] += $c; q[c] += $c * $c } n++ }
    END {
      printf "%s", name
      for (c = 1; c <= 3; c++) {
        m = s[c] / n; sd = sqrt((q[c] - n * m * m) / (n - 1))
        printf ",%.2f,%.2f", m, 2.262 * sd / sqrt(n)
      }
      printf "\n"
    }'
}
echo "variant,return_mean,return_ci95,length_mean,length_ci95,final_omega,final_omega_ci95" > "$out"
summary standardised >> "$out"
summary scaled >> "$out"
record_provenance gpomdp_rewards "$(dirname "$out")" "$runs"
column -s, -t "$out"

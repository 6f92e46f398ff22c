#!/usr/bin/env bash
# The adaptive KL bound on the exact-model cart-pole (docs/results-cartpole.md):
# REMPS (deploy/configs/cartpole_remps.txt) with fixed bounds ε in EPSILONS (default
# 10⁻⁴, 3·10⁻⁴, 10⁻³ — the thesis's —, 3·10⁻³, 10⁻²) against the adaptive bound started
# at 10⁻³ within [10⁻⁴, 10⁻²], with the dual's primal as the promise (adaptive) and with
# the projected prediction (projected), seeds 1-3, 400 iterations (a fifth of the thesis's
# 2000), two runs at a time; completed runs are kept. Per run: the first iteration with
# a return >= 1000, the mean return and ω over the last 20 iterations, and the KL of
# the last iteration (the bound in force). About 20 minutes on two cores.
#   bash deploy/experiments/adaptive_epsilon_cartpole.sh [RUNS_DIR]
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/adaptive-epsilon-cartpole}
epsilons=${EPSILONS:-0.0001 0.0003 0.001 0.003 0.01}
out=docs/data/cartpole/adaptive_epsilon.csv
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
mkdir -p "$runs" "$(dirname "$out")"

# shellcheck source=deploy/experiments/in_process_runs.sh
source deploy/experiments/in_process_runs.sh
# run NAME [--set ...]: one run of cartpole_remps.txt, 400 iterations.
run() {
  local name=$1
  shift
  run_in_process "$name" deploy/configs/cartpole_remps.txt --set iterations=400 "$@"
}

variants=""
for epsilon in $epsilons; do variants="$variants fixed-$epsilon"; done
variants="$variants adaptive projected"
jobs=()
for variant in $variants; do
  for seed in 1 2 3; do jobs+=("$variant $seed"); done
done
for ((i = 0; i < ${#jobs[@]}; i += 2)); do
  for job in "${jobs[@]:i:2}"; do
    read -r variant seed <<< "$job"
    case $variant in
      fixed-*) run "$variant-s$seed" --set seed="$seed" --set algorithm.remps.epsilon="${variant#fixed-}" & ;;
      adaptive) run "adaptive-s$seed" --set seed="$seed" --set algorithm.remps.adaptive_epsilon.min=0.0001 \
                  --set algorithm.remps.adaptive_epsilon.max=0.01 & ;;
      projected) run "projected-s$seed" --set seed="$seed" --set algorithm.remps.adaptive_epsilon.min=0.0001 \
                   --set algorithm.remps.adaptive_epsilon.max=0.01 \
                   --set algorithm.remps.adaptive_epsilon.prediction=ADAPTIVE_PREDICTION_PROJECTED & ;;
    esac
  done
  wait
done
echo "variant,seed,first_iteration_return_1000,return_last20,omega_last20,final_kl" > "$out"
for variant in $variants; do
  for seed in 1 2 3; do
    awk -F, -v v=$variant -v seed=$seed '
      NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "omega_0") w = i; if ($i == "kl") k = i }; next }
      { if (first == "" && $4 >= 1000) first = $1; ret[NR] = $4; om[NR] = $w; kl = $k; n = NR }
      END { for (j = n - 19; j <= n; j++) { r += ret[j]; o += om[j] }
            printf "%s,%s,%s,%.1f,%.3f,%s\n", v, seed, (first == "" ? "never" : first), r / 20, o / 20, kl }' \
      "$runs/$variant-s$seed/metrics.csv"
  done
done >> "$out"
record_provenance adaptive_epsilon_cartpole "$(dirname "$out")" "$runs"
column -s, -t "$out"

#!/usr/bin/env bash
# Online model refitting on the learned-model cart-pole (docs/results-cartpole.md):
# REMPS with the learned model (deploy/configs/cartpole_remps_refit.txt) refitted every
# 10 iterations, against the same runs with `epochs: 0`, which evaluate the model on
# each newest iteration without changing it (the learned model as fitted once). Seeds
# SEEDS (default 1-10), ITERATIONS iterations (default 500) of TRANSITIONS transitions
# (default 10 000, a fifth of the shipped config's, for compute: docs/results-cartpole.md
# says why), a window of WINDOW transitions (default 50 000), two runs at a time,
# in-process. Then per
# run: the mean return and ω over the last 20 iterations, the best ω of the final
# policy (`remps sweep`, 300 episodes per ω) and the model's ω-score on the last held-out
# iteration; and per refit the ω-score over the seeds. About 50 minutes on two cores.
# Needs runs/cartpole-model (bash deploy/experiments/cartpole.sh runs/cartpole model).
#   bash deploy/experiments/model_refit.sh [RUNS_DIR [SECTION...]]   (runs, report)
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/model-refit}
shift || true
sections=${*:-runs report}
seeds=${SEEDS:-1 2 3 4 5 6 7 8 9 10}
iterations=${ITERATIONS:-500}
transitions=${TRANSITIONS:-10000}
window=${WINDOW:-50000}
data=docs/data/cartpole
grid=1,1.5,2,2.8,4,5.5,7,8,10,12
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
[ -f runs/cartpole-model/model.pb ] ||
  { echo "make the model first: bash deploy/experiments/cartpole.sh runs/cartpole model" >&2; exit 1; }
mkdir -p "$runs" "$data"

# shellcheck source=deploy/experiments/in_process_runs.sh
source deploy/experiments/in_process_runs.sh
# run NAME [--set ...]: one run of cartpole_remps_refit.txt at this script's scale.
run() {
  local name=$1
  shift
  run_in_process "$name" deploy/configs/cartpole_remps_refit.txt --set iterations="$iterations" \
    --set transitions_per_iteration="$transitions" --set model.refit.window_transitions="$window" "$@"
}

for section in $sections; do
  case $section in
  runs)
    for s in $seeds; do
      echo "model refit: seed $s ($(date +%H:%M:%S))"
      run "refit-s$s" --set seed="$s" &
      run "fixed-s$s" --set seed="$s" --set model.refit.epochs=0 &
      wait
    done
    ;;
  report)
    out=$data/model_refit.csv
    echo "variant,seed,return_last20,omega_last20,best_omega,best_return,return_at_final_omega,score,score_se" > "$out"
    for variant in fixed refit; do
      for s in $seeds; do
        dir=$runs/$variant-s$s
        read -r ret omega < <(awk -F, '
          NR == 1 { for (i = 1; i <= NF; i++) if ($i == "omega_0") w = i; next }
          { ret[NR] = $4; om[NR] = $w; n = NR }
          END { for (j = n - 19; j <= n; j++) { r += ret[j]; o += om[j] }
                printf "%.1f %.3f\n", r / 20, o / 20 }' "$dir/metrics.csv")
        "$remps" sweep "$dir" --omega "$grid" --episodes 300 > "$dir/sweep.csv"
        read -r best_omega best_return < <(awk -F, 'NR > 1 && ($3 > best || best == "") {
          best = $3; w = $1 } END { print w, best }' "$dir/sweep.csv")
        at_final=$("$remps" sweep "$dir" --omega "$omega" --episodes 300 | awk -F, 'NR == 2 { print $3 }')
        score=$(tail -n 1 "$dir/model.csv" | awk -F, '{ print $9 "," $10 }')
        echo "$variant,$s,$ret,$omega,$best_omega,$best_return,$at_final,$score"
      done
    done >> "$out"
    column -s, -t "$out"
    # The model's ω-score on each held-out iteration, over the seeds.
    score=$data/model_refit_score.csv
    echo "variant,refit,after_iteration,score_mean,score_min,score_max,se_mean,held_out_ll_mean" > "$score"
    for variant in fixed refit; do
      awk -F, -v v=$variant '
        FNR == 1 { next }
        { k = $1; it[k] = $2; s[k] += $9; se[k] += $10; ll[k] += $6; n[k]++
          if (!(k in lo) || $9 < lo[k]) lo[k] = $9; if (!(k in hi) || $9 > hi[k]) hi[k] = $9 }
        END { for (k = 0; k in n; k++)
                printf "%s,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f\n", v, k, it[k], s[k] / n[k], lo[k], hi[k],
                       se[k] / n[k], ll[k] / n[k] }' "$runs/$variant"-s*/model.csv
    done >> "$score"
    record_provenance model_refit "$data" "$runs"
    ;;
  *) echo "unknown section '$section' (runs, report)" >&2; exit 2 ;;
  esac
done

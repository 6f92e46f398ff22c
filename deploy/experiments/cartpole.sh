#!/usr/bin/env bash
# Reproduces docs/results-cartpole.md: the configurable cart-pole (thesis §5.2) through
# `remps run` with actor processes — REMPS and G(PO)MDP with the exact model and with a
# learned one — then the tables and figures.
#   bash deploy/experiments/cartpole.sh [RUNS_DIR [SECTION...]]
# RUNS_DIR defaults to runs/cartpole; SECTIONs (default all, in this order): model,
# exact, gpomdp, learned, report, seeds (per-seed final values). A run that already completed in RUNS_DIR is kept,
# so an interrupted reproduction continues where it stopped. Set SEEDS (default
# "1 2 3 4 5") and LEARNED_ITERATIONS (default 500) to change the scale. On the
# 2-core machine of docs/performance.md: model 15 s, exact ~45 min, gpomdp ~15 min,
# learned ~75 min.
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}  # REMPS: another build of the binaries
runs=${1:-runs/cartpole}
shift || true
sections=${*:-model exact gpomdp learned report seeds}
seeds=${SEEDS:-1 2 3 4 5}
learned_iterations=${LEARNED_ITERATIONS:-500}
model_dir=runs/cartpole-model
data=docs/data/cartpole
figures=docs/figures
mkdir -p "$data" "$figures"
# shellcheck source=deploy/experiments/distributed_runs.sh
source deploy/experiments/distributed_runs.sh

for section in $sections; do
  case $section in
  model)
    echo "cartpole: learned model (collect 200 000 transitions, fit, evaluate)"
    rm -rf "$model_dir"
    "$remps" collect deploy/configs/cartpole_remps.txt --out "$model_dir/data" \
      --transitions 200000 --actors 2 --omega-range 0.5:15 --seed 1 2>&1 | grep -v '\[info\]'
    "$remps" collect deploy/configs/cartpole_remps.txt --out "$model_dir/test" \
      --transitions 50000 --actors 2 --omega-range 0.5:15 --seed 2 2>&1 | grep -v '\[info\]'
    "$remps" fit "$model_dir/data" --out "$model_dir/model.pb" --hidden 16 --epochs 30 \
      --seed 1 | tee "$model_dir/fit.log" | tail -n 1
    {
      tail -n 1 "$model_dir/fit.log"
      "$remps" evaluate "$model_dir/model.pb" "$model_dir/test" \
        --exact deploy/configs/cartpole_remps.txt
    } > "$data/model.txt"
    grep -E '^epoch' "$model_dir/fit.log" |
      awk 'BEGIN { print "epoch,train_ll,held_out_ll" } { print $2 "," $5 "," $7 }' |
      sed 's|/[0-9]*,|,|' > "$data/model_fit.csv"
    cat "$data/model.txt"
    ;;
  exact)
    echo "cartpole: REMPS, exact model, 2000 iterations of 100 000 transitions"
    for s in $seeds; do run "remps-exact-s$s" deploy/configs/cartpole_remps.txt --set seed=$s; done
    ;;
  gpomdp)
    echo "cartpole: G(PO)MDP, exact and learned model, 2000 iterations of 250 episodes"
    for s in $seeds; do
      run "gpomdp-exact-s$s" deploy/configs/cartpole_gpomdp.txt --set seed=$s
      run "gpomdp-learned-s$s" deploy/configs/cartpole_gpomdp_learned.txt --set seed=$s
    done
    ;;
  learned)
    # The learner's projection on 2 threads (sampler_threads sets the learner's
    # threads too; the actors are idle while it projects): 0.22 s an iteration
    # instead of 0.33 s, results equal up to rounding.
    echo "cartpole: REMPS, learned model, $learned_iterations iterations of 50 000 transitions"
    for s in $seeds; do
      run "remps-learned-s$s" deploy/configs/cartpole_remps_learned.txt --set seed=$s \
        --set iterations="$learned_iterations" --set sampler_threads=2
    done
    ;;
  report)
    echo "cartpole: tables and figures"
    echo "method,column,final_mean,ci_low,ci_high,runs" > "$data/final.csv"
    for method in remps-exact gpomdp-exact remps-learned gpomdp-learned; do
      ls -d "$runs/$method"-s* > /dev/null 2>&1 || continue
      for column in omega_0 return_mean length_mean; do
        "$remps" aggregate --column "$column" "$runs/$method"-s* |
          tail -n 1 | awk -F, -v m="$method" -v c="$column" '{ print m "," c "," $2 "," $3 "," $4 "," $5 }' \
          >> "$data/final.csv"
        "$remps" aggregate --column "$column" "$runs/$method"-s* > "$data/${method}_${column}.csv"
      done
    done
    "$remps" plot --out "$figures/cartpole_exact" --title "cart-pole, exact model" \
      --group REMPS "$runs"/remps-exact-s* --group "G(PO)MDP" "$runs"/gpomdp-exact-s*
    "$remps" plot --out "$figures/cartpole_learned" --title "cart-pole, learned model" \
      --group REMPS "$runs"/remps-learned-s* --group "G(PO)MDP" "$runs"/gpomdp-learned-s*
    record_provenance cartpole "$data" "$runs"
    column -s, -t "$data/final.csv"
    ;;
  seeds)
    # Per seed of each method that has completed runs: the final ω, return and episode
    # length, and the first iteration whose return reached 1600.
    for method in remps-exact gpomdp-exact remps-learned gpomdp-learned; do
      ls -d "$runs/$method"-s* > /dev/null 2>&1 || continue
      out="$data/${method}_seeds.csv"
      echo "seed,final_omega,final_return,final_length,first_iteration_return_1600" > "$out"
      for dir in "$runs/$method"-s*; do
        grep -qs 'status: "completed"' "$dir/summary.pb.txt" "$dir/summary.txt" || continue
        awk -F, -v seed="${dir##*-s}" '
          NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
          { omega = $col["omega_0"]; ret = $col["return_mean"]; len = $col["length_mean"] }
          first == "" && ret != "" && ret != "nan" && ret + 0 >= 1600 { first = $col["iteration"] }
          END { print seed "," omega "," ret "," len "," first }' "$dir/metrics.csv"
      done | sort -t, -k1,1n >> "$out"
      echo "$out: $(($(wc -l < "$out") - 1)) seeds"
    done
    ;;
  *) echo "unknown section '$section' (model, exact, gpomdp, learned, report, seeds)" >&2; exit 2 ;;
  esac
done

#!/usr/bin/env bash
# The car-setup driving task (thesis §5.3, Fig. 5.9) through `remps run` with actor
# processes: REMPS (policy and setup, disjoint projection, learned model) against REPS
# (policy only, setup fixed at ω = 0.5), from a random Gaussian MLP policy.
#   bash deploy/experiments/racing.sh [RUNS_DIR [SECTION...]]
# RUNS_DIR defaults to runs/racing; SECTIONs (default: model runs report remedies
# sensitivity, in that order): model (the learned model REMPS uses), runs (REPS and
# REMPS), report (tables, figures, reference-driver laps of the final setups),
# torcs (those setups in real TORCS, for a TORCS track), control (after runs: REPS
# with the setup fixed at each REMPS seed's final one), remedies (REMPS with a
# trust region on ω and with the bias-corrected disjoint projection; REPS with the
# setup fixed at ω = 0, the setup the sensitivity section finds best for early
# policies), sensitivity (the REPS policies' returns under other setups), refit
# (REMPS whose learned model is refitted online every 5 iterations, and REPS),
# long (for longer runs in their own RUNS_DIR, after runs: REPS at ω = 0 and
# bias-corrected REMPS, and a table of every method there). Completed runs are
# kept. SEEDS (default "1 2 3 4 5"), ITERATIONS (default
# 100) and TRANSITIONS per iteration (default 20000) set the scale. TRACK (default
# technical) is the simulator's track for every run, model and lap: a TORCS track
# as torcs:NAME, whose data, model and figures then go to docs/data/racing-NAME/,
# runs/racing-model-NAME and docs/figures/racing-NAME*; section torcs races the
# start and each REMPS run's final setup there in real TORCS (berniw 4). Writes
# docs/data/racing/ and docs/figures/racing/ for technical.
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}
runs=${1:-runs/racing}
shift || true
sections=${*:-model runs report remedies sensitivity}
seeds=${SEEDS:-1 2 3 4 5}
iterations=${ITERATIONS:-100}
transitions=${TRANSITIONS:-20000}
track=${TRACK:-technical}
if [ "$track" = technical ]; then
  suffix=""
else
  suffix="-${track#torcs:}"
  suffix=${suffix//[^A-Za-z0-9-]/_}
fi
model_dir=runs/racing-model$suffix
data=docs/data/racing$suffix
figures=docs/figures
on_track=(--set environment.racing.track="$track")
mkdir -p "$data" "$figures"
# shellcheck source=deploy/experiments/distributed_runs.sh
source deploy/experiments/distributed_runs.sh

# variant METHOD SEED: one run of a remedy — remps-tr (a trust region on ω, applied by
# the configurator), remps-bc (the bias-corrected disjoint projection) or reps-zero
# (REPS with the setup fixed at 0).
variant() {
  local method=$1 s=$2 config=deploy/configs/racing_remps.txt extra
  local model=(--set model.learned_model_path="$model_dir/model.pb")
  case $method in
    remps-tr) extra=(--set configurator.max_change=0.05,0.05,0.05,0.05,0.05,0.05,0.05) ;;
    remps-bc) extra=(--set algorithm.remps.configuration_bias_correction=true) ;;
    remps-refit)
      extra=(--set model.refit.every=5 --set model.refit.window_transitions=50000
             --set model.refit.initial_data="$model_dir/data")
      ;;
    reps-zero)
      config=deploy/configs/racing_reps.txt model=()
      extra=(--set environment.initial_omega=0,0,0,0,0,0,0)
      ;;
    reps-final)
      config=deploy/configs/racing_reps.txt model=()
      extra=(--set environment.initial_omega="$(final_omega "$s")")
      ;;
    *) echo "unknown variant '$method'" >&2; exit 2 ;;
  esac
  run "$method-s$s" "$config" --set seed="$s" --set iterations="$iterations" \
    --set transitions_per_iteration="$transitions" "${on_track[@]}" "${model[@]}" "${extra[@]}"
}

# final_omega SEED: the setup REMPS seed SEED ended with, clamped to [0, 1].
final_omega() {
  tail -n 1 "$runs/remps-s$1/metrics.csv" | cut -d, -f13-19 |
    awk -F, '{ for (i = 1; i <= NF; i++) { v = $i < 0 ? 0 : ($i > 1 ? 1 : $i);
               printf "%s%.4f", (i > 1 ? "," : ""), v } }'
}

# reward_row SEED METHOD: "seed,method,reward_all,reward_last10,final_omega" of a run
# (the mean reward per step over all iterations and the last ten, the final setup).
reward_row() {
  awk -F, -v s="$1" -v m="$2" 'NR > 1 { all += $6; n++; last[n] = $6
      o = sprintf("%.2f %.2f %.2f %.2f %.2f %.2f %.2f", $13, $14, $15, $16, $17, $18, $19) }
    END { for (i = n - 9; i <= n; i++) l += last[i]
          printf "%s,%s,%.3f,%.3f,%s\n", s, m, all / n, l / 10, o }' "$runs/$2-s$1/metrics.csv"
}

for section in $sections; do
  case $section in
  model)
    echo "racing: learned model on $track (random policy, random setups: 100 000 transitions)"
    rm -rf "$model_dir"
    "$remps" collect deploy/configs/racing_reps.txt --out "$model_dir/data" \
      --transitions 100000 --actors 2 --seed 1 "${on_track[@]}" 2>&1 | grep -v '\[info\]'
    "$remps" collect deploy/configs/racing_reps.txt --out "$model_dir/test" \
      --transitions 20000 --actors 2 --seed 2 "${on_track[@]}" 2>&1 | grep -v '\[info\]'
    "$remps" fit "$model_dir/data" --out "$model_dir/model.pb" --hidden 32 --epochs 20 \
      --seed 1 | tee "$model_dir/fit.log" | tail -n 1
    {
      tail -n 1 "$model_dir/fit.log"
      "$remps" evaluate "$model_dir/model.pb" "$model_dir/test"
    } > "$data/model.txt"
    cat "$data/model.txt"
    ;;
  runs)
    echo "racing: REPS and REMPS, $iterations iterations of $transitions transitions"
    for s in $seeds; do
      for method in reps remps; do
        run "$method-s$s" "deploy/configs/racing_$method.txt" --set seed=$s \
          --set iterations="$iterations" --set transitions_per_iteration="$transitions" \
          "${on_track[@]}" $([ $method = remps ] && echo --set model.learned_model_path="$model_dir/model.pb")
      done
    done
    ;;
  report)
    echo "racing: tables and figures"
    echo "method,column,final_mean,ci_low,ci_high,runs" > "$data/final.csv"
    for method in reps remps; do
      for column in reward_mean return_mean length_mean omega_0 omega_2; do
        "$remps" aggregate --column "$column" "$runs/$method"-s* |
          tail -n 1 | awk -F, -v m="$method" -v c="$column" '{ print m "," c "," $2 "," $3 "," $4 "," $5 }' \
          >> "$data/final.csv"
      done
    done
    "$remps" plot --out "$figures/racing$suffix" --columns reward_mean,return_mean,omega_0,omega_2 \
      --title "car-setup task ($track track)" \
      --group REPS "$runs"/reps-s* --group REMPS "$runs"/remps-s*
    # Per seed: the mean reward per step over all iterations and the last ten.
    echo "seed,method,reward_all,reward_last10,final_omega" > "$data/seeds.csv"
    for s in $seeds; do
      for method in reps remps; do reward_row "$s" "$method" >> "$data/seeds.csv"; done
    done
    column -s, -t "$data/seeds.csv"
    # The reference driver's lap at the start setup and at each REMPS run's last.
    echo "run,omega,completed,lap_time_s" > "$data/lap_times.csv"
    echo "start,0.5 0.5 0.5 0.5 0.5 0.5 0.5,$("$remps" racing-sweep --track "$track" \
      --parameter 0 --values 0.5 | tail -n 1 | cut -d, -f4,5)" >> "$data/lap_times.csv"
    for s in $seeds; do
      omega=$(final_omega "$s")
      lap=$("$remps" racing-sweep --track "$track" --omega "$omega" --parameter 0 --values "${omega%%,*}" |
        tail -n 1 | cut -d, -f4,5)
      echo "remps-s$s,${omega//,/ },$lap" >> "$data/lap_times.csv"
    done
    record_provenance "racing$suffix" "$data" "$runs"
    column -s, -t "$data/final.csv"
    column -s, -t "$data/lap_times.csv"
    ;;
  torcs)
    # The setups of lap_times.csv (section report) raced by berniw 4 in real TORCS on
    # the track the runs learned on, one lap each.
    [ "${track#torcs:}" != "$track" ] || { echo "section torcs needs TRACK=torcs:NAME" >&2; exit 2; }
    echo "racing: the start and the final REMPS setups in TORCS (${track#torcs:})"
    echo "run,omega,completed,time_s,top_speed_mps,damage,wall_s,error" > "$data/torcs_laps.csv.part"
    tail -n +2 "$data/lap_times.csv" | while IFS=, read -r name omega _; do
      w=${omega// /,}
      row=$("$remps" torcs-sweep --track "${track#torcs:}" --parameter 0 --values "${w%%,*}" \
        --omega "$w" --jobs 1 2>/dev/null | tail -n 1) || true
      echo "$name,$omega,$(echo "$row" | cut -d, -f12-13),$(echo "$row" | cut -d, -f15-)" \
        >> "$data/torcs_laps.csv.part"
    done
    mv "$data/torcs_laps.csv.part" "$data/torcs_laps.csv"
    column -s, -t "$data/torcs_laps.csv"
    ;;
  control)
    # After runs: REPS with the setup fixed from the start at the one its seed's
    # REMPS run ended with, so that learning the setup and having it are told apart.
    echo "racing: REPS at each REMPS run's final setup, $iterations iterations"
    for s in $seeds; do variant reps-final "$s"; done
    echo "seed,method,reward_all,reward_last10,final_omega" > "$data/control.csv"
    for s in $seeds; do
      for method in reps remps reps-final; do reward_row "$s" "$method" >> "$data/control.csv"; done
    done
    column -s, -t "$data/control.csv"
    ;;
  remedies)
    echo "racing: REMPS with a trust region on omega (0.05 per iteration, by the"
    echo "configurator) and with the bias-corrected disjoint projection"
    for s in $seeds; do
      for method in remps-tr remps-bc reps-zero; do variant $method "$s"; done
    done
    echo "seed,method,reward_all,reward_last10,final_omega" > "$data/remedies.csv"
    for s in $seeds; do
      for method in reps remps remps-tr remps-bc reps-zero; do
        reward_row "$s" "$method" >> "$data/remedies.csv"
      done
    done
    column -s, -t "$data/remedies.csv"
    "$remps" plot --out "$figures/racing_remedies" --columns reward_mean \
      --title "car-setup task: remedies (technical track)" \
      --group "REPS, omega 0.5" "$runs"/reps-s* --group "REPS, omega 0" "$runs"/reps-zero-s* \
      --group REMPS "$runs"/remps-s* --group "REMPS, trust region" "$runs"/remps-tr-s* \
      --group "REMPS, bias-corrected" "$runs"/remps-bc-s*
    ;;
  sensitivity)
    echo "racing: the final REPS policies under other setups (200 episodes each)"
    setups="0.5,0.5,0.5,0.5,0.5,0.5,0.5;0.8,0.5,0.8,0.5,0.5,0.5,0.5"
    setups="$setups;0,0,0,0,0,0,0;1,1,1,1,1,1,1;0,1,0.2,1,1,0,0;1,1,0.6,1,1,0,0"
    # One parameter at 0, the others at the start's 0.5.
    for k in 0 1 2 3 4 5 6; do
      setup=""
      for j in 0 1 2 3 4 5 6; do setup="$setup${setup:+,}$([ $j = $k ] && echo 0 || echo 0.5)"; done
      setups="$setups;$setup"
    done
    echo "seed,$("$remps" sweep "$runs/reps-s1" --omega 0.5,0.5,0.5,0.5,0.5,0.5,0.5 \
      --episodes 1 | sed -n 1p)" > "$data/sensitivity.csv"
    for s in $seeds; do
      "$remps" sweep "$runs/reps-s$s" --omega "$setups" --episodes 200 |
        tail -n +2 | sed "s/^/$s,/" >> "$data/sensitivity.csv"
    done
    column -s, -t "$data/sensitivity.csv"
    ;;
  refit)
    echo "racing: REMPS with its learned model refitted every 5 iterations, and REPS"
    for s in $seeds; do
      run "reps-s$s" deploy/configs/racing_reps.txt --set seed=$s \
        --set iterations="$iterations" --set transitions_per_iteration="$transitions"
      variant remps-refit "$s"
    done
    echo "seed,method,reward_all,reward_last10,final_omega" > "$data/refit.csv"
    for s in $seeds; do
      for method in reps remps remps-refit; do
        [ -f "$runs/$method-s$s/metrics.csv" ] || continue  # plain REMPS: section runs
        reward_row "$s" "$method" >> "$data/refit.csv"
      done
    done
    # The model's held-out figures per refit, over the seeds.
    echo "refit,after_iteration,held_out_ll_before,held_out_ll_after,runs" > "$data/refit_model.csv"
    awk -F, 'FNR == 1 { next } { k = $1; it[k] = $2; b[k] += $6; a[k] += $7; n[k]++ }
      END { for (k = 0; k in n; k++) printf "%d,%d,%.3f,%.3f,%d\n", k, it[k], b[k] / n[k], a[k] / n[k], n[k] }' \
      "$runs"/remps-refit-s*/model.csv >> "$data/refit_model.csv"
    column -s, -t "$data/refit.csv"
    column -s, -t "$data/refit_model.csv"
    ;;
  long)
    echo "racing: REPS at omega 0 and bias-corrected REMPS, $iterations iterations"
    for s in $seeds; do
      for method in reps-zero remps-bc; do variant $method "$s"; done
    done
    echo "method,seed,reward_last10,reward_all,final_omega" > "$data/long_runs.csv"
    for method in reps remps reps-zero remps-bc; do
      for s in $seeds; do
        [ -f "$runs/$method-s$s/metrics.csv" ] || continue
        awk -F, -v s="$s" -v m="$method" 'NR > 1 { all += $6; n++; last[n] = $6
            o = sprintf("%.2f %.2f %.2f %.2f %.2f %.2f %.2f", $13, $14, $15, $16, $17, $18, $19) }
          END { for (i = n - 9; i <= n; i++) l += last[i]
                printf "%s,%s,%.3f,%.3f,%s\n", m, s, l / 10, all / n, o }' \
          "$runs/$method-s$s/metrics.csv" >> "$data/long_runs.csv"
      done
    done
    column -s, -t "$data/long_runs.csv"
    ;;
  *) echo "unknown section '$section' (model, runs, report, torcs, control, remedies, sensitivity, refit, long)" >&2; exit 2 ;;
  esac
done

# Sourced by the experiment scripts that run in-process (adaptive_epsilon_cartpole.sh,
# model_refit.sh). Expects $remps (the remps binary) and $runs (the runs directory).

# run_in_process NAME CONFIG [ARGS...]: `remps run CONFIG --actors 0 ARGS` into
# $runs/NAME, its output in $runs/NAME.log; skipped if NAME already completed, so an
# interrupted reproduction continues where it stopped.
run_in_process() {
  local name=$1 config=$2
  shift 2
  if grep -qs 'status: "completed"' "$runs/$name/summary.pb.txt" "$runs/$name/summary.txt"; then return; fi
  rm -rf "${runs:?}/$name"
  "$remps" run "$config" --actors 0 --out "$runs/$name" "$@" > "$runs/$name.log" 2>&1
}

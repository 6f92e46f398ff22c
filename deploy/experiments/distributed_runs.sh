# Sourced by the experiment scripts that run through actor processes (cartpole.sh,
# racing.sh). Expects $remps (the remps binary) and $runs (the runs directory); makes
# $runs/logs and checks that the binary was built.
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
mkdir -p "$runs/logs"

# run NAME CONFIG [--set ...]: `remps run --actors 2` into $runs/NAME, its output in
# $runs/logs/NAME.log; skipped if NAME already completed, so an interrupted
# reproduction continues where it stopped.
run() {
  local name=$1 config=$2
  shift 2
  if grep -qs 'status: "completed"' "$runs/$name/summary.pb.txt" "$runs/$name/summary.txt"; then
    echo "  $name: completed before, kept"
    return
  fi
  rm -rf "${runs:?}/$name"
  echo "  $name"
  "$remps" run "$config" --actors 2 --out "$runs/$name" "$@" > "$runs/logs/$name.log" 2>&1
}

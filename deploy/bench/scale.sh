#!/usr/bin/env bash
# The scale figures of docs/performance.md ("Scale"), on this machine, with the latency
# environment (a step that waits STEP_MS, default 1 ms; deploy/configs/latency_remps.txt)
# so that hundreds of simulators share the cores. Everything runs over shared memory on
# domains of its own; every process and file a run leaves is removed.
#
#   deploy/bench/scale.sh [OUT_DIR [SECTION...]]
#
# Sections (default: all; about 15 minutes at STEP_MS=1):
#   workers    N rollout workers in min(N, 8) actor processes, N = WORKERS_N
#              (default "1 16 64 128 256 512"), PER_WORKER transitions each per
#              iteration (default 1000): join time, collection rate against the ideal
#              N × (one worker's rate), each actor process's resident and shared
#              memory, open files and mapped port files.
#   processes  N actor processes of one worker, N = PROCESSES_N (default
#              "1 16 32 64 96 110"): the same figures, and where joining stops (a run
#              whose actors do not all join within 90 s is reported as failed).
#   idle       the learner's CPU while N actor processes wait for work (the learner
#              waits for an operator's approval), N = IDLE_N (default "8 32 64").
#   faults     256 workers in 32 processes of 8: kill -9 of 3 processes (26 workers,
#              10%) in the middle of an iteration, and the learner killed -9 after
#              its second iteration and the run resumed with every process started
#              at once; each run's metrics against the in-process run's.
# REMPS: another build's remps binary.
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}
step_ms=${STEP_MS:-1}
out=${1:-runs/bench-scale}
sections=("${@:2}")
want() { [ ${#sections[@]} -eq 0 ] || [[ " ${sections[*]} " == *" $1 "* ]]; }
config=deploy/configs/latency_remps.txt
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
source deploy/bench/lib.sh
rm -rf "$out"
mkdir -p "$out"
marker="$out/.start"
touch "$marker"

column_mean() {  # FILE NAME FIRST_ROW: mean of column NAME over data rows FIRST_ROW.. (0-based)
  awk -F, -v name="$2" -v first="$3" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
    NR - 2 >= first { s += $c; n++ }
    END { if (n) printf "%.6f", s / n; else print "nan" }' "$1"
}
pids_of() { awk -v role="$2" '$1 == role { print $NF }' "$1/processes.txt"; }
# The mean over the actor processes of RUN_DIR of: resident KiB, shared KiB, open
# files, mapped Fast DDS port files.
actor_footprint() {
  local rss=0 shared=0 fds=0 ports=0 n=0 pid
  for pid in $(pids_of "$1" actor); do
    [ -d "/proc/$pid" ] || continue
    rss=$((rss + $(kib "$pid" VmRSS)))
    shared=$((shared + $(kib "$pid" RssShmem) + $(kib "$pid" RssFile)))
    fds=$((fds + $(ls "/proc/$pid/fd" 2> /dev/null | wc -l)))
    ports=$((ports + $(grep -c 'fastrtps_port' "/proc/$pid/maps" 2> /dev/null || true)))
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || { echo "nan nan nan nan"; return; }
  echo "$((rss / n)) $((shared / n)) $((fds / n)) $((ports / n))"
}
domain=$((100 + $$ % 60))

# run NAME ACTORS WORKERS TRANSITIONS [LIMIT_S]: one run of 3 iterations; prints one
# table row, or the row of a failed run. Samples the footprint once the first
# iteration is done.
run() {
  local name=$1 actors=$2 workers=$3 transitions=$4 limit=${5:-300}
  local dir="$out/$name" log="$out/$name.log"
  domain=$(((domain + 1 - 100) % 60 + 100))
  local start end
  start=$(date +%s.%N)
  timeout "$limit" "$remps" run "$config" --actors "$actors" --workers-per-actor "$workers" \
    --domain "$domain" --out "$dir" --set iterations=3 \
    --set transitions_per_iteration="$transitions" \
    --set "environment.registered.params.step_wait_ms=$step_ms" > "$log" 2>&1 &
  local launcher=$! footprint="nan nan nan nan" learner_cpu=nan
  while kill -0 $launcher 2> /dev/null; do
    if [ "$footprint" = "nan nan nan nan" ] && [ "$(rows "$dir/metrics.csv")" -ge 2 ]; then
      footprint=$(actor_footprint "$dir")
    fi
    sleep 0.2  # polling the run's progress, bounded by timeout
  done
  local rc=0
  wait $launcher || rc=$?
  end=$(date +%s.%N)
  remove_orphans "$marker"
  local join
  join=$(grep -o 'joined in [0-9.]* s' "$log" | grep -o '[0-9.]*' || true)
  if [ $rc -ne 0 ] || [ "$(rows "$dir/metrics.csv")" -lt 4 ]; then
    printf '%-22s %6d %4d %8s  failed (exit %d): %s\n' "$name" "$actors" "$workers" "${join:--}" \
      $rc "$(grep -m1 -E 'error|abort|what\(\)|heard of' "$log" || tail -n 1 "$log")"
    return 1
  fi
  local collection rate
  collection=$(column_mean "$dir/metrics.csv" collection_s 1)
  rate=$(echo "$transitions / $collection" | bc -l)
  printf '%-22s %6d %4d %8.2f %10.0f %9.3f %8s %8s %6s %6s %7.1f\n' "$name" "$actors" "$workers" \
    "$join" "$rate" "$collection" $footprint "$(echo "$end - $start" | bc -l)"
  echo "$rate" > "$out/$name.rate"
}

header() {
  printf '%-22s %6s %4s %8s %10s %9s %8s %8s %6s %6s %7s\n' run procs wkrs join_s \
    rate_per_s collect_s rss_kib shr_kib fds ports wall_s
}

if want workers; then
  echo "== N rollout workers in min(N, 8) actor processes, step ${step_ms} ms"
  header
  single=""
  for n in ${WORKERS_N:-1 16 64 128 256 512}; do
    p=$((n < 8 ? n : 8))
    transitions=$((n * ${PER_WORKER:-1000}))
    run "workers-$n" $p $((n / p)) $transitions || continue
    [ -n "$single" ] || single=$(cat "$out/workers-$n.rate")
    printf '%-22s ideal %.0f/s, efficiency %.1f%%\n' "" "$(echo "$single * $n" | bc -l)" \
      "$(echo "100 * $(cat "$out/workers-$n.rate") / ($single * $n)" | bc -l)"
  done
fi

if want processes; then
  echo "== N actor processes of one worker, step ${step_ms} ms (90 s limit each)"
  header
  for n in ${PROCESSES_N:-1 16 32 64 96 110}; do
    run "processes-$n" "$n" 1 $((n * 1000 > 4000 ? n * 1000 : 4000)) 90 || true
  done
fi

if want idle; then
  echo "== the learner's CPU while N actor processes wait (10 s)"
  for n in ${IDLE_N:-8 32 64}; do
    domain=$(((domain + 1 - 100) % 60 + 100))
    dir="$out/idle-$n"
    timeout 120 "$remps" run "$config" --actors "$n" --domain "$domain" --out "$dir" \
      --set iterations=1 --set configurator.manual_approval=true > "$out/idle-$n.log" 2>&1 &
    launcher=$!
    for _ in $(seq 600); do  # bounded: 60 s for every actor to join
      grep -q 'joined in' "$out/idle-$n.log" 2> /dev/null && break
      sleep 0.1
    done
    learner=$(pids_of "$dir" learner)
    before=$(cpu_ticks "$learner")
    sleep 10
    after=$(cpu_ticks "$learner")
    hz=$(getconf CLK_TCK)
    printf '%4d actors: learner %.1f%% of a core, %.1f us per actor per second\n' "$n" \
      "$(echo "100 * ($after - $before) / $hz / 10" | bc -l)" \
      "$(echo "1000000 * ($after - $before) / $hz / 10 / $n" | bc -l)"
    kill -INT $launcher 2> /dev/null || true
    wait $launcher 2> /dev/null || true
    remove_orphans "$marker"
  done
fi

if want faults; then
  echo "== faults at 256 workers (32 processes of 8), step ${step_ms} ms"
  transitions=128000 iterations=4
  overrides=(--set iterations=$iterations --set transitions_per_iteration=$transitions)
  "$remps" run "$config" --actors 0 --out "$out/faults-reference" "${overrides[@]}" \
    --set environment.registered.params.step_wait_ms=0 > "$out/faults-reference.log" 2>&1
  domain=$(((domain + 1 - 100) % 60 + 100))
  dir="$out/faults-kill"
  timeout 300 "$remps" run "$config" --actors 32 --workers-per-actor 8 --domain $domain \
    --out "$dir" "${overrides[@]}" \
    --set "environment.registered.params.step_wait_ms=$step_ms" > "$dir.log" 2>&1 &
  launcher=$!
  for _ in $(seq 1200); do  # bounded: 120 s for the first iteration
    [ "$(rows "$dir/metrics.csv")" -ge 2 ] && break
    sleep 0.1
  done
  sleep 0.3  # into the second iteration's collection
  victims=$(pids_of "$dir" actor | sed -n 1,3p)
  kill -9 $victims
  killed_at=$(date +%s.%N)
  rc=0
  wait $launcher || rc=$?
  remove_orphans "$marker"
  same=no
  [ "$(untimed "$dir/metrics.csv")" = "$(untimed "$out/faults-reference/metrics.csv")" ] && same=yes
  printf 'kill -9 of 3 of 32 actor processes: exit %d, same metrics as in-process: %s, %s\n' \
    $rc $same "$(grep -c 'silent for' "$dir.log" || true) silent-actor redos logged"
  printf '  iteration of the kill: %.2f s (the others %s s)\n' \
    "$(awk -F, 'NR == 3 { print $NF }' "$dir/metrics.csv")" \
    "$(awk -F, 'NR > 1 && NR != 3 { printf "%.2f ", $NF }' "$dir/metrics.csv")"

  domain=$(((domain + 1 - 100) % 60 + 100))
  dir="$out/faults-resume"
  timeout 300 "$remps" run "$config" --actors 32 --workers-per-actor 8 --domain $domain \
    --out "$dir" "${overrides[@]}" \
    --set "environment.registered.params.step_wait_ms=$step_ms" > "$dir.log" 2>&1 &
  launcher=$!
  for _ in $(seq 1200); do
    [ "$(rows "$dir/metrics.csv")" -ge 3 ] && break
    sleep 0.1
  done
  kill -9 "$(pids_of "$dir" learner)"
  wait $launcher || true
  remove_orphans "$marker"
  start=$(date +%s.%N)
  rc=0
  timeout 300 "$remps" run "$config" --resume "$dir" --actors 32 --workers-per-actor 8 \
    --domain $domain "${overrides[@]}" \
    --set "environment.registered.params.step_wait_ms=$step_ms" > "$dir-resumed.log" 2>&1 || rc=$?
  remove_orphans "$marker"
  same=no
  [ "$(untimed "$dir/metrics.csv")" = "$(untimed "$out/faults-reference/metrics.csv")" ] && same=yes
  printf 'learner killed after iteration 2, resumed with 32 processes started at once: exit %d, %s, same metrics as in-process: %s\n' \
    $rc "$(grep -o 'joined in [0-9.]* s' "$dir-resumed.log" || echo 'no join line')" $same
fi

#!/usr/bin/env bash
# The distributed runtime's figures of docs/performance.md, measured on this machine
# with the cart-pole workload (deploy/configs/cartpole_remps.txt, 100 000 transitions
# per iteration): the wall time per iteration over DDS against in-process, side by
# side; collection rate with 1 and 2 actors; CPU of an actor waiting for work; time
# from SIGKILL of an actor to its work being reassigned; resident memory over a
# 500-iteration run. Everything runs over shared memory on domains of its own.
#
#   deploy/bench/runtime.sh [OUT_DIR [SECTION...]]   (about 20 minutes for all)
# OUT_DIR defaults to runs/bench-runtime; SECTIONs are overhead, scaling,
# scaling-racing (the same on the racing task, whose steps cost about 50 times more;
# about 12 minutes), idle, kill and memory (default: all). REMPS: another build's
# remps binary, for side-by-side figures; REPS: repetitions of the overhead and
# scaling sections (default 3).
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}
reps=$(seq "${REPS:-3}")
out=${1:-runs/bench-runtime}
sections=("${@:2}")
want() { [ ${#sections[@]} -eq 0 ] || [[ " ${sections[*]} " == *" $1 "* ]]; }
config=deploy/configs/cartpole_remps.txt
domain=$((100 + $$ % 60))
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"

# column FILE NAME FIRST_ROW: mean of column NAME over data rows FIRST_ROW.. (0-based).
column_mean() {
  awk -F, -v name="$2" -v first="$3" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
    NR - 2 >= first { s += $c; n++ }
    END { if (n) printf "%.6f", s / n; else print "nan" }' "$1"
}
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
kib() { awk -v key="$2:" '$1 == key { print $2 }' "/proc/$1/status"; }
pid_of() { awk -v role="$2" '$0 ~ "^" role " " { print $NF }' "$1/processes.txt"; }
rows() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }
# remove_orphans MARKER: a SIGKILLed participant cannot delete its shared-memory
# files (nor release the ports of its peers); remove the Fast DDS files newer than
# MARKER that no running process maps.
remove_orphans() {
  local mapped
  mapped=$(cat /proc/[0-9]*/maps 2> /dev/null | grep -o '/dev/shm/[^ ]*' | sort -u || true)
  find /dev/shm -maxdepth 1 -newer "$1" \( -name 'fastrtps_*' -o -name 'sem.fastrtps_*' -o -name 'fast_datasharing_*' \) |
    while read -r f; do grep -qxF "$f" <<< "$mapped" || rm -f "$f"; done
}

if want overhead; then
echo "== wall time per iteration, iterations 2-20, ${REPS:-3} repetitions, alternating"
for r in $reps; do
  "$remps" run "$config" --set iterations=20 --actors 0 --out "$out/inproc-$r" > /dev/null
  "$remps" run "$config" --set iterations=20 --actors 2 --domain $domain \
    --out "$out/dds-$r" > /dev/null
  for kind in inproc dds; do
    m="$out/$kind-$r/metrics.csv"
    printf '%-7s rep %d: wall %.1f ms  collection %.1f ms  projection %.1f ms\n' "$kind" $r \
      "$(echo "$(column_mean "$m" wall_s 2) * 1000" | bc -l)" \
      "$(echo "$(column_mean "$m" collection_s 2) * 1000" | bc -l)" \
      "$(echo "$(column_mean "$m" projection_s 2) * 1000" | bc -l)"
  done
done
fi

# collection_run CONFIG TRANSITIONS ITERATIONS MODE DIR: one run of MODE (N actors,
# or tN: the in-process sampler with N threads, no transport) and its mean collection
# time over iterations 2.. in ms.
collection_run() {
  local mode=(--actors "$4") file=status.csv
  if [[ $4 == t* ]]; then mode=(--actors 0 --set sampler_threads=${4#t}); file=metrics.csv; fi
  "$remps" run "$1" --set iterations="$3" --set transitions_per_iteration="$2" \
    "${mode[@]}" --domain $domain --out "$5" > /dev/null
  echo "$(column_mean "$5/$file" collection_s 1) * 1000" | bc -l
}

if want scaling; then
echo "== collection rate, 1 000 000 transitions per iteration, iterations 2-5, ${REPS:-3} repetitions"
echo "   (N actors, and tN: the in-process sampler with N threads, no transport)"
for r in $reps; do
  for n in 1 2 t1 t2; do
    ms=$(collection_run "$config" 1000000 5 $n "$out/scaling-$n-$r")
    printf 'rep %d, %-2s: collection %.1f ms -> %.2f M transitions/s\n' $r $n "$ms" \
      "$(echo "1000 / $ms" | bc -l)"
  done
done
fi

if want scaling-racing; then
echo "== collection rate, racing (REPS, 120 000 transitions per iteration), iterations 2-3, ${REPS:-3} repetitions"
for r in $reps; do
  for n in 1 2 t1 t2; do
    ms=$(collection_run deploy/configs/racing_reps.txt 120000 3 $n "$out/racing-$n-$r")
    printf 'rep %d, %-2s: collection %.1f ms -> %.0f k transitions/s\n' $r $n "$ms" \
      "$(echo "120000 / $ms" | bc -l)"
  done
done
fi

if want idle; then
echo "== an actor waiting for work, 10 s"
"$(dirname "$remps")"/remps-actor --config "$config" --run-id idle --actor-id 0 --domain $domain \
  --profiles deploy/dds/profiles.xml 2> /dev/null &
idle=$!
# Let it start (participant creation costs CPU once), then measure.
for _ in $(seq 50); do [ -r "/proc/$idle/stat" ] && break; sleep 0.1; done
sleep 2
before=$(cpu_ticks $idle)
sleep 10
after=$(cpu_ticks $idle)
kill -TERM $idle; wait $idle || true
printf 'idle actor: %.2f%% of a core\n' "$(echo "($after - $before) * 100 / $(getconf CLK_TCK) / 10" | bc -l)"
fi

if want kill; then
echo "== SIGKILL of an actor mid-run"
touch "$out/kill.marker"
"$remps" run "$config" --set iterations=60 --actors 2 --domain $domain \
  --out "$out/kill" > "$out/kill.log" 2>&1 &
launcher=$!
until [ "$(rows "$out/kill/metrics.csv")" -ge 11 ]; do sleep 0.05; done
killed_at=$(date +%s.%N)
kill -KILL "$(pid_of "$out/kill" 'actor 1')"
wait $launcher
line=$(grep -m1 'silent for' "$out/kill.log" || true)
stamp=$(echo "$line" | sed -n 's/^\[\([0-9:.]*\)\].*/\1/p')  # [HH:MM:SS.mmm] of today
if [ -n "$stamp" ]; then
  detected_at=$(date -d "$stamp" +%s.%N)
  printf 'kill -> reassignment: %.2f s (%s)\n' "$(echo "$detected_at - $killed_at" | bc -l)" \
    "$(echo "$line" | sed 's/.*\] //')"
else
  echo "no reassignment logged (the actor died between iterations?)"
fi
echo "run completed with $(($(rows "$out/kill/metrics.csv") - 1)) of 60 iterations"
remove_orphans "$out/kill.marker"
fi

if want memory; then
echo "== resident memory over 500 iterations (2 actors)"
"$remps" run "$config" --set iterations=500 --actors 2 --domain $domain \
  --out "$out/memory" > /dev/null &
launcher=$!
learner="" actor=""
line_l="learner RSS (KiB) at iteration" line_a="actor 0 RSS (KiB) at iteration"
for at in 50 200 350 495; do
  until [ "$(rows "$out/memory/metrics.csv")" -ge $((at + 1)) ]; do sleep 0.2; done
  [ -n "$learner" ] || { learner=$(pid_of "$out/memory" learner); actor=$(pid_of "$out/memory" 'actor 0'); }
  line_l="$line_l $at: $(kib $learner VmRSS)"; line_a="$line_a $at: $(kib $actor VmRSS)"
done
hwm_l=$(kib $learner VmHWM); hwm_a=$(kib $actor VmHWM)
wait $launcher
echo "$line_l; peak $hwm_l"
echo "$line_a; peak $hwm_a"
fi

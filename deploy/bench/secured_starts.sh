#!/usr/bin/env bash
# How often a secured run's start stalls in Fast DDS 2.9's handshake, and whether
# the actors heal it (docs/security.md, "Known limitations"): RUNS secured runs of
# the chain REMPS config (ITERATIONS iterations, ACTORS actors, shared memory), one
# after the other, each with every process joining at once (REMPS_SECURED_JOIN_AT_ONCE=1:
# no join offsets, the race's worst case; AT_ONCE=0 keeps the offsets, as a plain
# `remps run --security` does). With HEAL=0 the actors and the configurator do not
# join again, the control. Per run: exit status, wall time, and the joins made again;
# a summary at the end. A progress line per run.
#
#   deploy/bench/secured_starts.sh [RUNS [ACTORS [OUT_DIR]]]   (about 8 s a run)
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}  # REMPS: another build's (a copy the bench can keep)
runs=${1:-200}
actors=${2:-2}
out=${3:-runs/bench-secured-starts}
iterations=${ITERATIONS:-5}
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
"$remps" security init "$out/sec" --actors "$actors" > /dev/null
domain=$((180 + $$ % 40))
: > "$out/rows.txt"
for i in $(seq 1 "$runs"); do
  run="$out/run-$i"
  start=$(date +%s%N)
  rc=0
  REMPS_SECURED_JOIN_AT_ONCE=${AT_ONCE:-1} REMPS_JOIN_HEAL=${HEAL:-1} \
    "$remps" run deploy/configs/chain_remps.txt --actors "$actors" --security "$out/sec" \
    --domain "$domain" --set iterations="$iterations" --out "$run" > "$run.log" 2>&1 || rc=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  rejoins=$(grep -c "the join stalled" "$run.log" || true)
  printf '%d %d %d.%03d %d\n' "$i" "$rc" $((ms / 1000)) $((ms % 1000)) "$rejoins" |
    tee -a "$out/rows.txt"
  # The log stays. A role still writing its last lines can make rm fail on a
  # directory that is not empty yet: that must not end the benchmark.
  rm -rf "$run" 2> /dev/null || rm -rf "$run" || true
done
awk '{ n++; if ($2 != 0) failed++; if ($4 > 0) healed++; joins += $4; s += $3
       if ($3 > max) max = $3 }
     END { printf "%d runs, %d failed, %d with a stalled join (%d joins made again), mean %.1f s, longest %.1f s\n",
                  n, failed, healed, joins, s / n, max }' "$out/rows.txt" | tee "$out/summary.txt"

#!/usr/bin/env bash
# The Prometheus exporter's figures of docs/performance.md, on this machine with the
# cart-pole workload (deploy/configs/cartpole_remps.txt, 2 actors): the learner's wall
# time per iteration with the exporter off and on (a real Prometheus scraping it every
# second), in alternating pairs, and how far the metrics Prometheus holds lag behind the
# processes' own reports. Everything runs on loopback and on DDS domains of its own.
#
#   deploy/bench/exporter.sh [OUT_DIR [PAIRS [ITERATIONS]]]   (about 2 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=build/bin/remps
out=${1:-runs/bench-exporter}
pairs=${2:-3}
iterations=${3:-40}
config=deploy/configs/cartpole_remps.txt
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
command -v prometheus > /dev/null || { echo "prometheus is missing (deploy/install_deps.sh)" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out/runs"

# A Prometheus of its own, scraping the runs under $out/runs.
source deploy/prometheus/local_prometheus.sh
trap 'kill $prometheus_pid 2> /dev/null; wait $prometheus_pid 2> /dev/null || true' EXIT
start_local_prometheus "$out"
port=$prometheus_port
query() {
  curl -s --max-time 5 "http://127.0.0.1:$port/api/v1/query" --data-urlencode "query=$1" |
    python3 -c 'import json, sys; r = json.load(sys.stdin)["data"]["result"]; print(r[0]["value"][1] if r else "nan")'
}
# mean wall_s per iteration of a run, its first iteration (start-up) left out.
wall_mean() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") c = i; next }
           NR > 2 { s += $c; n++ } END { printf "%.6f", s / n }' "$1/status.csv"
}

domain=$((150 + $$ % 50))
# start_run NAME [FLAGS...]: remps run in the background; its pid in $launcher.
start_run() {
  local run="$out/runs/$1"
  "$remps" run "$config" --actors 2 --set iterations="$iterations" --out "$run" \
    --domain "$domain" "${@:2}" > "$run.log" 2>&1 &
  launcher=$!
}
for pair in $(seq 1 "$pairs"); do
  for mode in off on; do
    if [ "$mode" = on ]; then start_run "$mode-$pair" --prometheus 127.0.0.1:0
    else start_run "$mode-$pair"; fi
    wait "$launcher"
    echo "$mode $pair $(wall_mean "$out/runs/$mode-$pair")" | tee -a "$out/walls.txt"
  done
done
# The median of the pairs' ratios (the runs' own spread is larger than the effect),
# and what the exporter itself spent: its CPU seconds over its lifetime.
awk '{ w[$1, $2] = $3; if ($1 == "on") pairs++ } END {
       for (p = 1; p <= pairs; p++) print w["on", p] / w["off", p], w["off", p], w["on", p] }' \
  "$out/walls.txt" | sort -g | awk '{ r[NR] = $1; off += $2; on += $3 } END {
       median = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
       printf "wall per iteration: exporter off %.1f ms, on %.1f ms; on/off per pair: median %.3f, min %.3f, max %.3f (%d pairs)\n",
              1e3 * off / NR, 1e3 * on / NR, median, r[1], r[NR], NR }' | tee "$out/summary.txt"
grep -h "exported for" "$out"/runs/on-*.log | awk '{ life += $5; cpu += $8 } END {
       printf "exporter CPU: %.2f s over %.1f s of exporting (%.2f%% of one core)\n", cpu, life, 100 * cpu / life }' |
  tee -a "$out/summary.txt"

# A separate run (its timing is not compared: the queries cost CPU too): how old the
# newest actor report that Prometheus holds is, sampled while the run goes on.
start_run lag --prometheus 127.0.0.1:0
lags=()
for _ in $(seq 1 400); do
  [ "$(query 'count(remps_actor_up)')" = 2 ] && break
  sleep 0.05
done
for _ in $(seq 1 10); do
  lag=$(query 'max(time() - timestamp(remps_actor_last_report_age_seconds) + remps_actor_last_report_age_seconds)')
  [ "$lag" != nan ] && lags+=("$lag")
  sleep 0.3
done
wait "$launcher"
printf '%s\n' "${lags[@]}" | sort -g | awk '{ v[NR] = $1 } END {
       printf "metrics lag behind the reports: median %.2f s, max %.2f s (%d samples)\n",
              v[int((NR + 1) / 2)], v[NR], NR }' | tee -a "$out/summary.txt"

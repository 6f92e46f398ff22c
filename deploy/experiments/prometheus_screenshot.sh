#!/usr/bin/env bash
# The picture of docs/operations.md: Prometheus's graph of per-actor throughput
# (run_actor:remps_actor_transitions:rate30s) during a 2-actor cart-pole run, taken
# with headless Chromium (Debian's `chromium`, not among the build's dependencies:
# install it to retake the picture). Prometheus and the run stay on loopback.
#
#   deploy/experiments/prometheus_screenshot.sh [OUT_PNG [SECONDS]]   (about 2 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
png=${1:-docs/figures/prometheus-actor-throughput.png}
seconds=${2:-60}
remps=build/bin/remps
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
command -v chromium > /dev/null || { echo "chromium is missing (apt-get install chromium)" >&2; exit 2; }
work=$(mktemp -d)
source deploy/prometheus/local_prometheus.sh
start_local_prometheus "$work" deploy/prometheus/rules.yml
port=$prometheus_port
"$remps" run deploy/configs/cartpole_remps.txt --actors 2 --set iterations=100000 \
  --out "$work/runs/cartpole" --domain $((200 + $$ % 30)) --prometheus 127.0.0.1:0 \
  > "$work/run.log" 2>&1 &
launcher=$!
cleanup() {
  kill "$launcher" 2> /dev/null || true
  wait "$launcher" 2> /dev/null || true
  kill "$prometheus_pid" 2> /dev/null || true
  wait "$prometheus_pid" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
echo "prometheus_screenshot: letting the run go for $seconds s"
sleep "$seconds"  # the length of the graph, not synchronisation
query='run_actor:remps_actor_transitions:rate30s'
url="http://127.0.0.1:$port/graph?g0.expr=$(python3 -c 'import sys, urllib.parse; print(urllib.parse.quote(sys.argv[1]))' "$query")&g0.tab=0&g0.range_input=1m"
mkdir -p "$(dirname "$png")"
# Tall enough for the graph's x-axis and its legend (the series' labels), which
# Prometheus draws below the plot.
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,1080 \
  --virtual-time-budget=20000 --screenshot="$(realpath -m "$png")" "$url" 2> "$work/chromium.log"
echo "prometheus_screenshot: wrote $png"

# Sourced by the bench and experiment scripts: a Prometheus of their own on a free
# loopback port, scraping every second the runs whose exporters write
# DIR/runs/prometheus_targets/*.json.
#
#   start_local_prometheus DIR [RULE_FILE...]
# sets prometheus_port and prometheus_pid, and returns once the server is ready (at
# most 30 s). Its config, data and log stay in DIR. The caller stops it.
start_local_prometheus() {
  local dir rules="" rule
  dir=$(realpath "$1")
  shift
  for rule in "$@"; do rules+="'$(realpath "$rule")', "; done
  prometheus_port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  cat > "$dir/prometheus.yml" <<YML
global: {scrape_interval: 1s, evaluation_interval: 1s, scrape_timeout: 1s}
rule_files: [${rules%, }]
scrape_configs:
  - job_name: remps
    honor_labels: true
    file_sd_configs:
      - files: ['$dir/runs/prometheus_targets/*.json']
        refresh_interval: 1s
YML
  prometheus --config.file="$dir/prometheus.yml" --storage.tsdb.path="$dir/data" \
    --web.listen-address="127.0.0.1:$prometheus_port" --log.level=warn > "$dir/prometheus.log" 2>&1 &
  prometheus_pid=$!
  local _
  for _ in $(seq 1 300); do
    grep -q Ready <<< "$(curl -s --max-time 1 "http://127.0.0.1:$prometheus_port/-/ready")" && return 0
    sleep 0.1  # polling the server's readiness, bounded
  done
  echo "local_prometheus: not ready in 30 s (see $dir/prometheus.log)" >&2
  return 1
}

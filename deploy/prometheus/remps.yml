# Prometheus scrape config for remps runs on this machine. Every run started with
# `remps run ... --prometheus ADDR:PORT` (or `remps monitor RUN_DIR --prometheus ...`)
# writes runs/prometheus_targets/<run>.json, which the file-based discovery below picks
# up within seconds; the run's exporter is one process (the monitor), whatever the
# number of actors. Paths are relative to this file: start Prometheus from the
# repository root with
#
#   prometheus --config.file=deploy/prometheus/remps.yml \
#       --storage.tsdb.path=/var/tmp/remps-prometheus --web.listen-address=127.0.0.1:9090
#
# or edit `files` to where your runs are.
global:
  scrape_interval: 1s       # metrics at most about 2 s behind the processes' reports
  evaluation_interval: 1s
  scrape_timeout: 1s

rule_files:
  - rules.yml
  - alerts.yml

scrape_configs:
  - job_name: remps
    honor_labels: true      # run_id and role come from the exporter
    file_sd_configs:
      - files:
          - ../../runs/prometheus_targets/*.json
        refresh_interval: 5s

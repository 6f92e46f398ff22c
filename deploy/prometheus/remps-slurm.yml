# Prometheus scrape config for remps runs launched as Slurm jobs. The job's monitor
# listens on every interface (`--prometheus 0.0.0.0:9464`) of the node that runs the
# learner and writes prometheus_targets/<run>.json beside the run directory, with that
# node's host name; put the run directories on a file system the Prometheus host
# shares, and point `files` at their prometheus_targets directory (one glob covers
# every job).
global:
  scrape_interval: 1s
  evaluation_interval: 1s
  scrape_timeout: 1s

rule_files:
  - rules.yml
  - alerts.yml

scrape_configs:
  - job_name: remps-slurm
    honor_labels: true
    file_sd_configs:
      - files:
          - /srv/remps/runs/prometheus_targets/*.json
        refresh_interval: 10s

# Recording rules: transitions per second per actor and per run, over 30 s.
groups:
  - name: remps_throughput
    rules:
      - record: run_actor:remps_actor_transitions:rate30s
        expr: rate(remps_actor_transitions_total[30s])
      - record: run:remps_actor_transitions:rate30s
        expr: sum by (run_id) (rate(remps_actor_transitions_total[30s]))
      - record: run:remps_learner_ingested_transitions:rate30s
        expr: sum by (run_id) (rate(remps_learner_ingested_transitions_total[30s]))

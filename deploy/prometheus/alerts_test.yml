# Unit tests of the alert rules: `promtool test rules deploy/prometheus/alerts_test.yml`
# (a ctest runs it).
rule_files:
  - rules.yml
  - alerts.yml

evaluation_interval: 1s

tests:
  # Actor 1 reports until 5 s, then falls silent: its report age grows by 1 s a second.
  # Actor 0 keeps reporting.
  - interval: 1s
    input_series:
      - series: 'remps_actor_last_report_age_seconds{run_id="r",role="actor",actor="1"}'
        values: '0 0.2 0.1 0.3 0.2 0+1x30'
      - series: 'remps_actor_last_report_age_seconds{run_id="r",role="actor",actor="0"}'
        values: '0.1x35'
    alert_rule_test:
      - eval_time: 12s
        alertname: RempsActorSilent
      - eval_time: 17s
        alertname: RempsActorSilent
        exp_alerts:
          - exp_labels:
              severity: warning
              run_id: r
              role: actor
              actor: "1"
            exp_annotations:
              summary: "actor 1 of run r has been silent for 12 s"
              description: >-
                The actor's process died, hangs or lost its connection. The learner
                hands its episodes to the other actors; restart it with the same
                arguments (processes.txt, bus.txt) and it rejoins.

  # After the run's end no actor is reported silent.
  - interval: 1s
    input_series:
      - series: 'remps_actor_last_report_age_seconds{run_id="r",role="actor",actor="1"}'
        values: '0+1x30'
      - series: 'remps_run_ended{run_id="r",role="learner"}'
        values: '1x30'
    alert_rule_test:
      - eval_time: 20s
        alertname: RempsActorSilent

  # Rejected batches: none for a minute, then five.
  - interval: 10s
    input_series:
      - series: 'remps_learner_rejected_batches_total{run_id="r",role="learner",kind="impersonation"}'
        values: '0x6 5x12'
    alert_rule_test:
      - eval_time: 50s
        alertname: RempsRejectedBatchesIncreasing
      - eval_time: 80s
        alertname: RempsRejectedBatchesIncreasing
        exp_alerts:
          - exp_labels:
              severity: warning
              run_id: r
              role: learner
              kind: impersonation
            exp_annotations:
              summary: "run r: batches rejected as impersonation"
              description: >-
                Someone publishes batches the learner refuses: another run on the
                domain ("unknown run id"), a second process under an actor id
                ("impersonation"), or a broken or hostile participant. The run's
                results are not affected; find the sender (rejected_batches.txt, the
                learner's log).
      # Two minutes later nothing new was rejected: the alert is over.
      - eval_time: 180s
        alertname: RempsRejectedBatchesIncreasing

  # The learner waits for the configurator from 10 s on.
  - interval: 1s
    input_series:
      - series: 'remps_learner_waiting_for_configurator_seconds{run_id="r",role="learner"}'
        values: '0x9 1+1x90'
    alert_rule_test:
      - eval_time: 60s
        alertname: RempsLearnerWaitingForConfigurator
      - eval_time: 75s
        alertname: RempsLearnerWaitingForConfigurator
        exp_alerts:
          - exp_labels:
              severity: critical
              run_id: r
              role: learner
            exp_annotations:
              summary: "run r: the learner has waited 66 s for the configurator"
              description: >-
                No decision on the proposed configuration. Is remps-configurator
                running? Does a decision wait for `remps approve RUN_DIR`?

  # Two actors at 500 transitions/s each for over an hour, then at 50 and 200.
  - interval: 10s
    input_series:
      - series: 'remps_actor_transitions_total{run_id="r",role="actor",actor="0"}'
        values: '0+5000x400 2000000+500x60'
      - series: 'remps_actor_transitions_total{run_id="r",role="actor",actor="1"}'
        values: '0+5000x400 2000000+2000x60'
    alert_rule_test:
      - eval_time: 3900s
        alertname: RempsThroughputDropped
      - eval_time: 4140s
        alertname: RempsThroughputDropped
        exp_alerts:
          - exp_labels:
              severity: warning
              run_id: r
            exp_annotations:
              summary: "run r: throughput below half of its last-hour median"
              description: >-
                Fewer transitions per second than usual: actors lost (see
                RempsActorSilent), a machine busy with other work, or the learner
                slower (its stage split, remps_learner_stage_seconds).

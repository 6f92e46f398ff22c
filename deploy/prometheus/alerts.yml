# Alerts on remps runs. A run that has ended (remps_run_ended 1) raises none.
groups:
  - name: remps_alerts
    rules:
      - alert: RempsActorSilent
        expr: |
          remps_actor_last_report_age_seconds > 10
            unless on (run_id) remps_run_ended == 1
        labels:
          severity: warning
        annotations:
          summary: "actor {{ $labels.actor }} of run {{ $labels.run_id }} has been silent for {{ $value | printf \"%.0f\" }} s"
          description: >-
            The actor's process died, hangs or lost its connection. The learner hands
            its episodes to the other actors; restart it with the same arguments
            (processes.txt, bus.txt) and it rejoins.

      - alert: RempsRejectedBatchesIncreasing
        expr: |
          increase(remps_learner_rejected_batches_total[1m]) > 0
        labels:
          severity: warning
        annotations:
          summary: "run {{ $labels.run_id }}: batches rejected as {{ $labels.kind }}"
          description: >-
            Someone publishes batches the learner refuses: another run on the domain
            ("unknown run id"), a second process under an actor id ("impersonation"),
            or a broken or hostile participant. The run's results are not affected;
            find the sender (rejected_batches.txt, the learner's log).

      - alert: RempsLearnerWaitingForConfigurator
        expr: |
          remps_learner_waiting_for_configurator_seconds > 60
        labels:
          severity: critical
        annotations:
          summary: "run {{ $labels.run_id }}: the learner has waited {{ $value | printf \"%.0f\" }} s for the configurator"
          description: >-
            No decision on the proposed configuration. Is remps-configurator running?
            Does a decision wait for `remps approve RUN_DIR`?

      - alert: RempsThroughputDropped
        expr: |
          run:remps_actor_transitions:rate30s
            < 0.5 * quantile_over_time(0.5, run:remps_actor_transitions:rate30s[1h])
          unless on (run_id) remps_run_ended == 1
        for: 1m
        labels:
          severity: warning
        annotations:
          summary: "run {{ $labels.run_id }}: throughput below half of its last-hour median"
          description: >-
            Fewer transitions per second than usual: actors lost (see
            RempsActorSilent), a machine busy with other work, or the learner slower
            (its stage split, remps_learner_stage_seconds).

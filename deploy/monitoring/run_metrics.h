// A run's figures in Prometheus's data model, built from the reports its
// processes publish (common/transport/messages.h ProcessReport): one exporter
// for the whole run, so that actors need no open port. Names follow
// Prometheus's conventions — the `remps_` prefix, base units, `_total` for
// counters, `_seconds` for durations — and every series carries the labels
// `run_id` and `role` (and `actor`, `kind`, `stage`, `outcome`, `dimension`
// where they apply). The full list, with meanings and units, is in
// docs/operations.md ("Monitoring").
//
// Counters are fed with the totals the processes report: a total that goes
// down (a restarted process counts from zero) is added anew, so an exported
// counter never decreases. Transport-free: the monitor feeds it what it reads
// from the report topic; MetricsEndpoint (metrics_endpoint.h) serves it.
//
// Thread safety: Update and Refresh from one thread; the registry may be
// scraped concurrently (prometheus-cpp's metrics are thread-safe).

#ifndef REMPS_DEPLOY_MONITORING_RUN_METRICS_H_
#define REMPS_DEPLOY_MONITORING_RUN_METRICS_H_

#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "common/transport/messages.h"

namespace remps {

class RunMetrics {
 public:
  using Clock = std::chrono::steady_clock;

  // An actor that has not reported for longer counts as silent
  // (remps_actor_up 0).
  static constexpr std::chrono::seconds kSilentAfter{2};

  RunMetrics();
  RunMetrics(const RunMetrics&) = delete;
  RunMetrics& operator=(const RunMetrics&) = delete;

  std::shared_ptr<prometheus::Registry> registry() const { return registry_; }

  // Takes one report, of any role; its sender's report age is 0 from now.
  void Update(const ProcessReport& report, Clock::time_point now);
  // Brings the seconds since each process's last report, and the actors'
  // liveness, up to `now`; call about once a second.
  void Refresh(Clock::time_point now);

 private:
  // A counter fed with reported totals.
  struct TotalCounter {
    prometheus::Counter* counter = nullptr;
    double last_total = 0;
    void Set(double total);
  };
  struct ActorSeries {
    TotalCounter transitions, episodes;
    prometheus::Gauge *busy_rate, *idle, *policy_version,
        *configuration_version, *last_report_age, *up;
    Clock::time_point last_report;
  };

  prometheus::Labels Labels(const ProcessReport& report) const;
  ActorSeries& ActorOf(const ProcessReport& report);
  void UpdateActor(const ProcessReport& report, Clock::time_point now);
  void UpdateLearner(const ProcessReport& report, Clock::time_point now);
  void UpdateConfigurator(const ProcessReport& report, Clock::time_point now);
  void SetGauge(prometheus::Family<prometheus::Gauge>& family,
                const prometheus::Labels& labels, double value);
  TotalCounter& CounterOf(prometheus::Family<prometheus::Counter>& family,
                          const prometheus::Labels& labels);

  std::shared_ptr<prometheus::Registry> registry_;
  // Actors.
  prometheus::Family<prometheus::Counter>& actor_transitions_;
  prometheus::Family<prometheus::Counter>& actor_episodes_;
  prometheus::Family<prometheus::Gauge>& actor_busy_rate_;
  prometheus::Family<prometheus::Gauge>& actor_idle_;
  prometheus::Family<prometheus::Gauge>& actor_policy_version_;
  prometheus::Family<prometheus::Gauge>& actor_configuration_version_;
  prometheus::Family<prometheus::Gauge>& actor_last_report_age_;
  prometheus::Family<prometheus::Gauge>& actor_up_;
  // The learner.
  prometheus::Family<prometheus::Gauge>& learner_iteration_;
  prometheus::Family<prometheus::Gauge>& learner_stage_seconds_;
  prometheus::Family<prometheus::Histogram>& learner_stage_histogram_;
  prometheus::Family<prometheus::Gauge>& learner_ingest_rate_;
  prometheus::Family<prometheus::Counter>& learner_ingested_;
  prometheus::Family<prometheus::Gauge>& learner_live_actors_;
  prometheus::Family<prometheus::Counter>& learner_late_batches_;
  prometheus::Family<prometheus::Counter>& learner_rejected_batches_;
  prometheus::Family<prometheus::Gauge>& learner_waiting_;
  // The learning curve, one gauge family per quantity (return, reward, …).
  std::map<std::string, prometheus::Family<prometheus::Gauge>*> learner_curve_;
  prometheus::Family<prometheus::Gauge>& learner_last_report_age_;
  prometheus::Family<prometheus::Gauge>& run_ended_;
  // The configurator.
  prometheus::Family<prometheus::Counter>& configurator_decisions_;
  prometheus::Family<prometheus::Gauge>& configurator_awaiting_approval_;
  prometheus::Family<prometheus::Gauge>& configurator_version_;
  prometheus::Family<prometheus::Gauge>& configurator_omega_;
  prometheus::Family<prometheus::Gauge>& configurator_last_report_age_;

  std::map<std::pair<std::string, uint32_t>, ActorSeries> actors_;
  std::map<prometheus::Labels, TotalCounter> counters_;
  // Per run: the last iteration whose time split went into the histograms,
  // and when the learner and the configurator last reported.
  std::map<std::string, uint64_t> observed_iteration_;
  std::map<std::string, Clock::time_point> learner_seen_, configurator_seen_;
};

}  // namespace remps

#endif  // REMPS_DEPLOY_MONITORING_RUN_METRICS_H_
